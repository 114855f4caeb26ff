<!-- expect: 6: <reach> on a body takes no 'duration': the hand follows the body until it gets there -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <bodies><body name="box" position="0 0.9 0.4"><box half-extents="0.04 0.04 0.04"/></body><body name="shelf" motion="static" position="0 1 0.6"><box half-extents="0.1 0.01 0.1"/></body></bodies>
  <tasks>
    <reach hand="left" body="box" position="0 0.06 0" duration="1"/>
  </tasks>
</scene>
