<!-- expect: 3: <character> 'asset': | environment.obj: no skeleton: the file has neither skinned meshes nor animated nodes -->
<scene version="1">
  <character name="a" asset="${resources}/meshes/environment.obj"/>
</scene>
