<!-- expect: 9: <key> needs at least one <joint> -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="pelvis.translation" type="root_translation"/>
      </layout>
      <key swing="0 90"/>
    </behavior>
  </character>
</scene>
