<!-- expect: 4: <behavior> 'file': | is a directory, not a file -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right" file="behaviors"/>
  </character>
</scene>
