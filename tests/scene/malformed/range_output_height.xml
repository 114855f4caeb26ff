<!-- expect: 4: <output> 'height' must be in [1, 8192], got '10000' -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <output height="10000"/>
</scene>
