<!-- expect: 5: only one <placement> is allowed here; the first is at line 4 -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <placement position="0 0 0"/>
    <placement position="1 0 0"/>
  </character>
</scene>
