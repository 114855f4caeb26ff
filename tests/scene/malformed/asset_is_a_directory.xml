<!-- expect: 3: <character> 'asset': | /resources/meshes is a directory, not a file -->
<scene version="1">
  <character name="a" asset="${resources}/meshes"/>
</scene>
