<!-- expect: 5: <reach> 'space' must be one of 'world', 'character', got 'local' -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <tasks>
    <reach hand="right" space="local" position="0 1 0"/>
  </tasks>
</scene>
