<!-- expect: 4: <output> 'duration': the run is 86400 s at 1000 fps: 86400000 steps; at most 1000000 -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <output fps="1000" duration="86400"/>
</scene>
