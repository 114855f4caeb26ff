<!-- expect: 4: <output> 8192 x 8192 is 67108864 pixels; at most 33177600 -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <output width="8192" height="8192"/>
</scene>
