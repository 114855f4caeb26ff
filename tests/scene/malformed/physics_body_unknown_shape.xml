<!-- expect: 5: unknown element <cube> in <body>; expected one of: <box>, <sphere>, <capsule>, <hull>, <mesh>, <path> -->
<scene version="1">
  <bodies>
    <body name="b">
      <cube size="1"/>
    </body>
  </bodies>
</scene>
