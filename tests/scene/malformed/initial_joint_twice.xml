<!-- expect: 6: <initial-posture>: joint 'spine_01' is set twice -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <initial-posture>
      <joint name="spine_01" values="0 1 0"/>
      <joint name="spine_01" values="0 2 0"/>
    </initial-posture>
  </character>
</scene>
