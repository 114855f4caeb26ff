<!-- expect: 8: <key> 'time' 0.5 must come after 1 (line 7): key times increase -->
<scene version="1">
  <bodies>
    <body name="b" motion="kinematic">
      <box half-extents="0.1 0.1 0.1"/>
      <path end="loop">
        <key time="1"/>
        <key time="0.5" position="1 0 0"/>
      </path>
    </body>
  </bodies>
</scene>
