<!-- expect: 9: <frame-key> 'corner' must be in [0, 3], got '4' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="pelvis.translation" type="root_translation"/>
      </layout>
      <frame-key corner="4">
        <joint name="spine_01" values="0 3 0"/>
      </frame-key>
    </behavior>
  </character>
</scene>
