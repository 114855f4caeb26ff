<!-- expect: 3: <character> 'asset': | environment.obj: no skeleton: assimp found 13 meshes without bones and no animated node in it -->
<scene version="1">
  <character name="a" asset="${resources}/meshes/environment.obj"/>
</scene>
