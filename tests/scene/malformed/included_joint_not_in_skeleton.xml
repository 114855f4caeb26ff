<!-- expect: behaviors/unknown_joint.xml:3: behavior joint 'spine_09' is neither a joint of character 'a' | (included from -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right" file="behaviors/unknown_joint.xml"/>
  </character>
</scene>
