<!-- expect: 4: <body> 'mass' must be > 0, got '-2' -->
<scene version="1">
  <bodies>
    <body name="b" mass="-2"><sphere radius="0.1"/></body>
  </bodies>
</scene>
