<!-- expect: 4: only one <physics> is allowed here; the first is at line 3 -->
<scene version="1">
  <physics/>
  <physics sleeping="false"/>
</scene>
