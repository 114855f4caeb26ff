<!-- expect: 5: <capsule> 'radius' must be in [0.001, 100000] m, got '0' -->
<scene version="1">
  <bodies>
    <body name="b">
      <capsule radius="0" half-length="0.1"/>
    </body>
  </bodies>
</scene>
