<!-- expect: 4: <mesh> 'file': | meshes/bad_vertex.obj:3: 'v' needs three numbers, got 'y' -->
<scene version="1">
  <obstacles>
    <mesh name="m" file="meshes/bad_vertex.obj"/>
  </obstacles>
</scene>
