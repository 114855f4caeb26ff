<!-- expect: 4: <placement> 'euler': each value must be in [-360, 360] degrees, got '400' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <placement euler="0 400 0"/>
  </character>
</scene>
