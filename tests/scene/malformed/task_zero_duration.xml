<!-- expect: 5: <reach> 'duration' must be in (0, 86400] s, got '0' -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <tasks>
    <reach hand="left" position="0 1 0.4" duration="0"/>
  </tasks>
</scene>
