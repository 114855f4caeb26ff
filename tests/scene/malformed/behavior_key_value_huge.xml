<!-- expect: 9: <key>: invalid_input (joint values must lie within +-1e+150, <swivel> values within +-1000000 rad) -->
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
