<!-- expect: 5: <hull> 'points' of body 'sheet' have no volume (all in one plane, or under 1 mm across along an axis) -->
<scene version="1">
  <bodies>
    <body name="sheet">
      <hull points="0 0 0  1 0 0  0 1 0  0 0 0.0001"/>
    </body>
  </bodies>
</scene>
