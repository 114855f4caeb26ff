<!-- expect: 4: a static <body> takes no 'mass': it never moves -->
<scene version="1">
  <bodies>
    <body name="b" motion="static" mass="3"><box half-extents="0.1 0.1 0.1"/></body>
  </bodies>
</scene>
