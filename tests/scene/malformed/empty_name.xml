<!-- expect: 3: <character> 'name' must not be empty -->
<scene version="1">
  <character name="" asset="builtin:default"/>
</scene>
