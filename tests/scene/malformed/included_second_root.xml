<!-- expect: behaviors/two_roots.xml:6: a second root element <behavior> | (included from -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right" file="behaviors/two_roots.xml"/>
  </character>
</scene>
