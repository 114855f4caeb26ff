<!-- expect: 5: <reach> 'start' must be in [0, 86400] s, got '-1' -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <tasks>
    <reach hand="left" position="0 1 0.4" start="-1"/>
  </tasks>
</scene>
