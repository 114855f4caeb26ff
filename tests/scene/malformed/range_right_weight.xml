<!-- expect: 3: <character> 'right-weight' must be in [0, 1], got '1.5' -->
<scene version="1">
  <character name="a" asset="builtin:default" right-weight="1.5"/>
</scene>
