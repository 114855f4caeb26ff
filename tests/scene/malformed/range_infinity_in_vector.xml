<!-- expect: 5: <reach> 'position': each value must be in [-100000, 100000] m, got 'inf' -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <tasks>
    <reach hand="right" position="0 inf 0"/>
  </tasks>
</scene>
