<!-- expect: 4: <output> 'duration' must be in (0, 86400] s, got '1e9' -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <output duration="1e9"/>
</scene>
