<!-- expect: 4: <box> 'half-extents': each value must be in (0, 100000] m, got '1e-400' -->
<scene version="1">
  <obstacles>
    <box name="b" half-extents="1 1e-400 1"/>
  </obstacles>
</scene>
