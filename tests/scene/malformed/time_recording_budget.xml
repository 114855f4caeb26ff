<!-- expect: 4: <output> 'duration': the run is 30000 s at 30 fps: 900001 frames of | joint transforms; at most 16777216 (about 1 GiB) -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <output fps="30" duration="30000"/>
</scene>
