<!-- expect: 4: <sphere> 'radius' must be in (0, 100000] m, got '0' -->
<scene version="1">
  <obstacles>
    <sphere name="s" radius="0"/>
  </obstacles>
</scene>
