<!-- expect: 4: every triangle has zero area -->
<scene version="1">
  <obstacles>
    <mesh name="m" file="meshes/flat.obj"/>
  </obstacles>
</scene>
