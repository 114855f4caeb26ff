<!-- expect: 3: <camera> 'up': each value must be in [-100000, 100000], got '-1e300' -->
<scene version="1">
  <camera up="0 -1e300 0"/>
</scene>
