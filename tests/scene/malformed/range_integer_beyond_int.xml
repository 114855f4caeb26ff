<!-- expect: 3: <output> 'width': expected an integer, got '99999999999' -->
<scene version="1">
  <output width="99999999999"/>
</scene>
