<!-- expect: behaviors/outside_frame.xml:5: <key> 'swing' (0, 179) lies outside the behavior's frame | (included from -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right" file="behaviors/outside_frame.xml"/>
  </character>
</scene>
