<!-- expect: behaviors/empty.xml:1: the file is empty; expected a <behavior> element | (included from -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right" file="behaviors/empty.xml"/>
  </character>
</scene>
