<!-- expect: 4: <mesh> 'file': | meshes/bad_face.obj:4: 'f' vertex '9' is not one of the 2 vertices so far -->
<scene version="1">
  <obstacles>
    <mesh name="m" file="meshes/bad_face.obj"/>
  </obstacles>
</scene>
