<!-- expect: 4: only one <output> is allowed here; the first is at line 3 -->
<scene version="1">
  <output fps="30"/>
  <output fps="60"/>
</scene>
