<!-- expect: 4: <mesh> 'file' | meshes/far_vertex.obj: vertex 2 (0 0 1e+09, after the scale) is not within +-100000 m -->
<scene version="1">
  <obstacles>
    <mesh name="m" file="meshes/far_vertex.obj"/>
  </obstacles>
</scene>
