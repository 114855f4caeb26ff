<!-- expect: 3: <character> needs 'asset' (a file, or "builtin:default") -->
<scene version="1">
  <character name="a"/>
</scene>
