<!-- expect: 5: <reach> 'hand' must be one of 'right', 'left', got 'middle' -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <tasks>
    <reach hand="middle" position="0 1 0"/>
  </tasks>
</scene>
