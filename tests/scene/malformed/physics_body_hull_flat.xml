<!-- expect: 5: <hull> 'points' of body 'wedge' have no volume (all in one plane, or under 1 mm across along an axis) -->
<scene version="1">
  <bodies>
    <body name="wedge">
      <hull points="0 0 0  1 0 0  0 1 0  1 1 0  0.5 0.5 0"/>
    </body>
  </bodies>
</scene>
