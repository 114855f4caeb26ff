<!-- expect: 5: <reach> 'start' must be in [0, 86400] s, got '1e9' -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <tasks>
    <reach hand="right" position="0.3 1.2 0.4" start="1e9"/>
  </tasks>
</scene>
