<!-- expect: 9: <key> 'swing' (0, 175) lies outside the behavior's frame (|x| < 120, |y| < 130 degrees -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="pelvis.translation" type="root_translation"/>
      </layout>
      <key swing="0 175">
        <joint name="spine_01" values="0 3 0"/>
      </key>
    </behavior>
  </character>
</scene>
