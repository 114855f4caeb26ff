<!-- expect: 4: <sphere> 'radius' must be > 0, got '0' -->
<scene version="1">
  <obstacles>
    <sphere name="s" radius="0"/>
  </obstacles>
</scene>
