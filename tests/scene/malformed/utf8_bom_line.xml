<!-- expect: 4: unknown element <bowl> in <scene> -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <bowl/>
</scene>
