<!-- expect: 5: the right-arm already has a behavior at line 4 -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right" file="${resources}/behaviors/normal.xml"/>
    <behavior arm="right" file="${resources}/behaviors/tired.xml"/>
  </character>
</scene>
