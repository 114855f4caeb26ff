<!-- expect: 5: <sphere> 'radius' must be in [0.001, 100000] m, got '1e-237' -->
<scene version="1">
  <bodies>
    <body name="b">
      <sphere radius="1e-237"/>
    </body>
  </bodies>
</scene>
