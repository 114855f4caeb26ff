<!-- expect: 4: <box> 'euler': each value must be in [-6.283185307179586, 6.283185307179586] radians, got '7' -->
<scene version="1" angles="radians">
  <obstacles>
    <box name="b" euler="0 7 0" half-extents="1 1 1"/>
  </obstacles>
</scene>
