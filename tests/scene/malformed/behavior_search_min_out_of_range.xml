<!-- expect: 5: <search> 'min' must be in [-360, 360] degrees, got '-1e300' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <search initial="30" min="-1e300" max="130"/>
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
