<!-- expect: 5: <reach> 'euler': each value must be in [-360, 360] degrees, got '-720' -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <tasks>
    <reach hand="right" position="0.3 1.2 0.4" euler="-720 0 0"/>
  </tasks>
</scene>
