<!-- expect: 5: <initial-posture> <joint> 'name': joint 'knee_x' is not in the skeleton of character 'a' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <initial-posture>
      <joint name="knee_x" values="0 0 0"/>
    </initial-posture>
  </character>
</scene>
