<!-- expect: 5: <reach> 'character': no character named 'bob'; expected one of: 'a' -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <tasks>
    <reach character="bob" hand="right" position="0 1 0.4"/>
  </tasks>
</scene>
