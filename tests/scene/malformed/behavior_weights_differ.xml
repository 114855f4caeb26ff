<!-- expect: 5: the two behaviors of character 'a' give different <weight> functions -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right" file="${resources}/behaviors/normal.xml"/>
    <behavior arm="left" file="${resources}/behaviors/tired.xml" mirror="true"/>
  </character>
</scene>
