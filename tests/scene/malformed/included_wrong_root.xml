<!-- expect: behaviors/wrong_root.xml:1: expected the root element <behavior>, got <scene> | (included from -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right" file="behaviors/wrong_root.xml"/>
  </character>
</scene>
