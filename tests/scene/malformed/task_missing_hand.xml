<!-- expect: 5: <reach> needs 'hand' (right or left) -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <tasks>
    <reach position="0 1 0.4"/>
  </tasks>
</scene>
