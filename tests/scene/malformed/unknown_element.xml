<!-- expect: 4: unknown element <teapot> in <scene>; expected one of: <variable>, <character> -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <teapot/>
</scene>
