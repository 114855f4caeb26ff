<!-- expect: 6: <reach> needs 'character' when the scene has 2 characters -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <character name="b" asset="builtin:default"/>
  <tasks>
    <reach hand="left" position="0 1 0.4"/>
  </tasks>
</scene>
