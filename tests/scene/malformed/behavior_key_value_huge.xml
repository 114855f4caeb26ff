<!-- expect: 11: joint 'pelvis.translation' is root_translation: each of its 'values' must be in [-1000, 1000] m, got 1e+200 -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="pelvis.translation" type="root_translation"/>
      </layout>
      <key swing="0 90">
        <joint name="spine_01" values="0 3 0"/>
        <joint name="pelvis.translation" values="0 1e200 0"/>
      </key>
    </behavior>
  </character>
</scene>
