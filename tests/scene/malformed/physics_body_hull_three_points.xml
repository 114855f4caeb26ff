<!-- expect: 5: <hull> of body 'b' needs at least 4 points, got 3 -->
<scene version="1">
  <bodies>
    <body name="b">
      <hull points="0 0 0  1 0 0  0 1 0"/>
    </body>
  </bodies>
</scene>
