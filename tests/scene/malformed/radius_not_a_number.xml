<!-- expect: 4: <sphere> 'radius': expected a number in (0, 100000] m, got 'big' -->
<scene version="1">
  <obstacles>
    <sphere name="s" radius="big"/>
  </obstacles>
</scene>
