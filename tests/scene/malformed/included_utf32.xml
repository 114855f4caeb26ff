<!-- expect: behaviors/utf32.xml:0: the file is UTF-32 | (included from -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right" file="behaviors/utf32.xml"/>
  </character>
</scene>
