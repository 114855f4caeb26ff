<!-- expect: 3: <output> 'csv' must not be empty -->
<scene version="1">
  <output csv=" "/>
</scene>
