<!-- expect: 9: <key> 'swing' (0, 175) lies outside the behavior's frame (|x| < 109.5445115, |y| < 130 degrees: the swing range plus the frame margin, the corners kept 10 degrees from a swing of pi) -->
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
