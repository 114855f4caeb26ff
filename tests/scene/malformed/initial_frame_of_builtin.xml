<!-- expect: 4: the built-in character has no animation frames -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <initial-posture from="frame" frame="0"/>
  </character>
</scene>
