<!-- expect: 4: <mesh> 'scale' must be in [1e-06, 1000000], got '0' -->
<scene version="1">
  <obstacles>
    <mesh name="m" file="${resources}/meshes/environment.obj" scale="0"/>
  </obstacles>
</scene>
