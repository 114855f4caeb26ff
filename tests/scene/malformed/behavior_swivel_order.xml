<!-- expect: 11: <swivel> needs min <= initial <= max, got min -15, initial 150, max 130 -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="pelvis.translation" type="root_translation"/>
      </layout>
      <key swing="0 90">
        <joint name="spine_01" values="0 3 0"/>
        <swivel initial="150" min="-15" max="130"/>
      </key>
    </behavior>
  </character>
</scene>
