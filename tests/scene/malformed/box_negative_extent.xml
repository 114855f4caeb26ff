<!-- expect: 4: <box> 'half-extents': each value must be in (0, 100000] m, got '-0.2' -->
<scene version="1">
  <obstacles>
    <box name="b" half-extents="0.1 -0.2 0.1"/>
  </obstacles>
</scene>
