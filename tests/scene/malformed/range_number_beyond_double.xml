<!-- expect: 4: <capsule> 'radius' must be in (0, 100000] m, got '1e400' -->
<scene version="1">
  <obstacles>
    <capsule name="c" radius="1e400" half-length="1"/>
  </obstacles>
</scene>
