<!-- expect: 4: <sphere> 'radius' must be in (0, 100000] m, got '1e308' -->
<scene version="1">
  <obstacles>
    <sphere name="s" radius="1e308"/>
  </obstacles>
</scene>
