<!-- expect: 4: <capsule> 'half-length' must be in [0, 100000] m, got '-1' -->
<scene version="1">
  <obstacles>
    <capsule name="c" radius="0.1" half-length="-1"/>
  </obstacles>
</scene>
