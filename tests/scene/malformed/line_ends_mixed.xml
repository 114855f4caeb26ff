<!-- expect: 6: unknown element <pot> in <scene> -->
<scene version="1">  <character name="a" asset="builtin:default"/>
  
  <pot/>
</scene>
