<!-- expect: behaviors/bad_values.xml:6: joint 'spine_01' is ball: 'values' expected 3 numbers, got '0 x 0' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right" file="behaviors/bad_values.xml"/>
  </character>
</scene>
