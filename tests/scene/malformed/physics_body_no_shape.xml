<!-- expect: 4: <body> needs a shape: <box>, <sphere>, <capsule>, <hull> or <mesh> -->
<scene version="1">
  <bodies>
    <body name="b" mass="1"/>
  </bodies>
</scene>
