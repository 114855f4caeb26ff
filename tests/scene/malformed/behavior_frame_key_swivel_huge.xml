<!-- expect: 11: <swivel> 'min' must be in [-360, 360] degrees, got '-1e300' -->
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
