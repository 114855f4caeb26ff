<!-- expect: 4: <initial-posture> 'relax' must be one of 'auto', 'always', 'never', got 'sometimes' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <initial-posture relax="sometimes"/>
  </character>
</scene>
