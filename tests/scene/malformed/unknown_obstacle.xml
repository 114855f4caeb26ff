<!-- expect: 4: unknown element <cube> in <obstacles>; expected one of: <box>, <sphere>, <capsule>, <mesh> -->
<scene version="1">
  <obstacles>
    <cube name="c"/>
  </obstacles>
</scene>
