<!-- expect: 3: the built-in character needs no 'fallback' -->
<scene version="1">
  <character name="a" asset="builtin:default" fallback="builtin:default"/>
</scene>
