<!-- expect: 5: a body named 'b' is already at line 4 -->
<scene version="1">
  <bodies>
    <body name="b"><box half-extents="0.1 0.1 0.1"/></body>
    <body name="b"><sphere radius="0.1"/></body>
  </bodies>
</scene>
