<!-- expect: 4: <body> 'mass' must be in [1e-06, 1000000000] kg, got '-2' -->
<scene version="1">
  <bodies>
    <body name="b" mass="-2"><sphere radius="0.1"/></body>
  </bodies>
</scene>
