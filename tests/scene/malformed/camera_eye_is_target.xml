<!-- expect: 3: <camera> 'eye' and 'target' must differ -->
<scene version="1">
  <camera eye="0 1 0" target="0 1 0"/>
</scene>
