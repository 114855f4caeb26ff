<!-- expect: 5: a second root element <scene> after the <scene> of line 2; a file has one root element -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
</scene>
<scene version="1"/>
