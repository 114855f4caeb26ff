<!-- expect: behaviors/malformed.xml:2: malformed XML | (included from -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right" file="behaviors/malformed.xml"/>
  </character>
</scene>
