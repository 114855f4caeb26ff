<!-- expect: 4: <body> 'mass': expected a number, got 'nan' -->
<scene version="1">
  <bodies>
    <body name="b" mass="nan"><box half-extents="0.1 0.1 0.1"/></body>
  </bodies>
</scene>
