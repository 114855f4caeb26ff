<!-- expect: 5: unknown attribute 'speed' on <reach> -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <tasks>
    <reach hand="right" position="0 1 0" speed="2"/>
  </tasks>
</scene>
