<!-- expect: 6: unknown attribute 'position' on <release>; expected one of: character, hand, start -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <bodies><body name="box" position="0 0.9 0.4"><box half-extents="0.04 0.04 0.04"/></body><body name="shelf" motion="static" position="0 1 0.6"><box half-extents="0.1 0.01 0.1"/></body></bodies>
  <tasks>
    <release hand="right" position="0 1 0.4" start="2"/>
  </tasks>
</scene>
