<!-- expect: 4: vertex 0 (5e+08 0 0, after the scale) is not within +-100000 m -->
<scene version="1">
  <obstacles>
    <mesh name="m" file="meshes/triangle.obj" scale="1000000"/>
  </obstacles>
</scene>
