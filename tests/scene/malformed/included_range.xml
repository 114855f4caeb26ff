<!-- expect: behaviors/weight_k.xml:5: <weight> 'k' must be in (0, 1], got '0' | (included from -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right" file="behaviors/weight_k.xml"/>
  </character>
</scene>
