<!-- expect: 4: <sphere> 'radius' must be in (0, 100000] m, got 'nan' -->
<scene version="1">
  <obstacles>
    <sphere name="s" radius="nan"/>
  </obstacles>
</scene>
