<!-- expect: 3: the built-in character takes no 'scale', 'up', 'forward' or 'ground' -->
<scene version="1">
  <character name="a" asset="builtin:default" scale="2"/>
</scene>
