<!-- expect: 6: <path> is for kinematic bodies (motion="kinematic") -->
<scene version="1">
  <bodies>
    <body name="b">
      <box half-extents="0.1 0.1 0.1"/>
      <path>
        <key time="0"/>
        <key time="1" position="1 0 0"/>
      </path>
    </body>
  </bodies>
</scene>
