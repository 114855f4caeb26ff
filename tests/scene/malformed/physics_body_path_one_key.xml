<!-- expect: 6: <path> needs at least two <key>s -->
<scene version="1">
  <bodies>
    <body name="b" motion="kinematic">
      <box half-extents="0.1 0.1 0.1"/>
      <path>
        <key time="0"/>
      </path>
    </body>
  </bodies>
</scene>
