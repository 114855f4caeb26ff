<!-- expect: 5: <reach> 'duration' must be in (0, 86400] s, got '1e10' -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <tasks>
    <reach hand="right" position="0.3 1.2 0.4" duration="1e10"/>
  </tasks>
</scene>
