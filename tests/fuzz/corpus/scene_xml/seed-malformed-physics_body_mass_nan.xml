<!-- expect: 4: <body> 'mass' must be in [1e-06, 1000000000] kg, got 'nan' -->
<scene version="1">
  <bodies>
    <body name="b" mass="nan"><box half-extents="0.1 0.1 0.1"/></body>
  </bodies>
</scene>
