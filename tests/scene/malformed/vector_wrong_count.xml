<!-- expect: 4: <sphere> 'position': expected 3 numbers, got 2 in '1 2' -->
<scene version="1">
  <obstacles>
    <sphere name="s" position="1 2" radius="0.1"/>
  </obstacles>
</scene>
