<!-- expect: 4: <output> 'fps' must be in (0, 1000] frames per second, got '5000' -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <output fps="5000"/>
</scene>
