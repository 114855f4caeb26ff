<!-- expect: 4: <box> takes 'euler' or 'quaternion', not both -->
<scene version="1">
  <obstacles>
    <box name="b" euler="0 0 0" quaternion="1 0 0 0" half-extents="1 1 1"/>
  </obstacles>
</scene>
