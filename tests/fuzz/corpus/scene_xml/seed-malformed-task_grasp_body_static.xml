<!-- expect: 7: <grasp> 'body': 'shelf' is static (line 4); a hand can take a dynamic or kinematic body -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <bodies><body name="box" position="0 0.9 0.4"><box half-extents="0.04 0.04 0.04"/></body><body name="shelf" motion="static" position="0 1 0.6"><box half-extents="0.1 0.01 0.1"/></body></bodies>
  <tasks>
    <reach hand="right" position="0 1 0.4"/>
    <grasp hand="right" body="shelf" position="0 0.06 0" start="1"/>
  </tasks>
</scene>
