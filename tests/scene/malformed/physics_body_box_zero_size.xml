<!-- expect: 5: <box> 'half-extents': each value must be in [0.001, 100000] m, got '0' -->
<scene version="1">
  <bodies>
    <body name="b">
      <box half-extents="0.1 0 0.1"/>
    </body>
  </bodies>
</scene>
