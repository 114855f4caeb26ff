<!-- expect: 3: <output> 'height': expected an integer, got '5.5' -->
<scene version="1">
  <output height="5.5"/>
</scene>
