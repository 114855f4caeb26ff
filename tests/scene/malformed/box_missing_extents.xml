<!-- expect: 4: <box> needs 'half-extents' -->
<scene version="1">
  <obstacles>
    <box name="b" position="0 0 1"/>
  </obstacles>
</scene>
