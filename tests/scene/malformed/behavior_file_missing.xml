<!-- expect: 4: <behavior> 'file': file not found: | /behaviors/nowhere.xml -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right" file="behaviors/nowhere.xml"/>
  </character>
</scene>
