<!-- expect: 5: an obstacle named 'b' is already at line 4 -->
<scene version="1">
  <obstacles>
    <sphere name="b" radius="1"/>
    <sphere name="b" radius="2"/>
  </obstacles>
</scene>
