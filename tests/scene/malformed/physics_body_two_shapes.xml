<!-- expect: 6: a <body> has one shape; <sphere> follows the one at line 5 -->
<scene version="1">
  <bodies>
    <body name="b">
      <box half-extents="0.1 0.1 0.1"/>
      <sphere radius="0.1"/>
    </body>
  </bodies>
</scene>
