<!-- expect: 3: <camera> 'eye': each value must be in [-100000, 100000] m, got '1e6' -->
<scene version="1">
  <camera eye="1e6 0 0"/>
</scene>
