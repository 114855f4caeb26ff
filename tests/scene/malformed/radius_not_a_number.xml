<!-- expect: 4: <sphere> 'radius': expected a number, got 'big' -->
<scene version="1">
  <obstacles>
    <sphere name="s" radius="big"/>
  </obstacles>
</scene>
