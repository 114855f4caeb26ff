<!-- expect: 5: a <mesh> body must be static (motion="static"): meshes do not move -->
<scene version="1">
  <bodies>
    <body name="ramp">
      <mesh file="${resources}/meshes/environment.obj"/>
    </body>
  </bodies>
</scene>
