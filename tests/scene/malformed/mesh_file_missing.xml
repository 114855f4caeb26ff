<!-- expect: 4: <mesh> 'file': file not found: -->
<scene version="1">
  <obstacles>
    <mesh name="m" file="no_such_mesh.obj"/>
  </obstacles>
</scene>
