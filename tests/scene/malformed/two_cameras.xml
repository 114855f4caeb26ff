<!-- expect: 4: only one <camera> is allowed here; the first is at line 3 -->
<scene version="1">
  <camera eye="0 1 3"/>
  <camera eye="0 1 4"/>
</scene>
