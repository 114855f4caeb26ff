<!-- expect: 4: a character named 'a' is already at line 3 -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <character name="a" asset="builtin:default"/>
</scene>
