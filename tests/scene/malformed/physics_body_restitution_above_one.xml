<!-- expect: 4: <body> 'restitution' must be in [0, 1], got '1.5' -->
<scene version="1">
  <bodies>
    <body name="b" restitution="1.5"><sphere radius="0.1"/></body>
  </bodies>
</scene>
