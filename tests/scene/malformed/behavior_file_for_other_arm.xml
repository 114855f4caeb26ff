<!-- expect: 4: behavior 'normal' ( -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="left" file="${resources}/behaviors/normal.xml"/>
  </character>
</scene>
