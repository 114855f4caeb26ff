<!-- expect: 12: a key at swing (0, 90) is already at line 9 -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="pelvis.translation" type="root_translation"/>
      </layout>
      <key swing="0 90">
        <joint name="spine_01" values="0 3 0"/>
      </key>
      <key swing="0 90">
        <joint name="spine_01" values="0 4 0"/>
      </key>
    </behavior>
  </character>
</scene>
