<!-- expect: 5: <reach> 'quaternion' must be a unit quaternion (w x y z), its norm is 0 -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <tasks>
    <reach hand="right" position="0 1 0" quaternion="0 0 0 0"/>
  </tasks>
</scene>
