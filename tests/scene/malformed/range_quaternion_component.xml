<!-- expect: 4: <placement> 'quaternion': each value must be in [-1.000001, 1.000001], got '1e308' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <placement quaternion="1e308 0 0 0"/>
  </character>
</scene>
