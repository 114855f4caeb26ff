<!-- expect: 5: <search> needs min <= initial <= max once the arm's defaults fill what is not given -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <search initial="140"/>
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="pelvis.translation" type="root_translation"/>
      </layout>
      <key swing="0 90">
        <joint name="spine_01" values="0 3 0"/>
      </key>
    </behavior>
  </character>
</scene>
