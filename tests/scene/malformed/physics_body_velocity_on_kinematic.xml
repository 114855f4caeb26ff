<!-- expect: 4: 'velocity' is for dynamic bodies; a kinematic body moves along its <path> -->
<scene version="1">
  <bodies>
    <body name="b" motion="kinematic" velocity="1 0 0"><box half-extents="0.1 0.1 0.1"/></body>
  </bodies>
</scene>
