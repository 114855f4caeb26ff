<!-- expect: 5: unknown element <kettle> in <scene> -->
<scene version="1">
  <character name="a" asset="builtin:default"/>

  <kettle/>
</scene>
