<!-- expect: 11: <swivel> values must lie within +-1000000 rad, min <= initial <= max -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="pelvis.translation" type="root_translation"/>
      </layout>
      <frame-key corner="2">
        <joint name="spine_01" values="0 3 0"/>
        <swivel initial="0" min="-1e300" max="1e300"/>
      </frame-key>
    </behavior>
  </character>
</scene>
