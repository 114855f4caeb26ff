<!-- expect: behaviors/unknown_element.xml:5: unknown element <keys> in <behavior> | (included from -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right" file="behaviors/unknown_element.xml"/>
  </character>
</scene>
