<!-- expect: 4: <capsule> 'quaternion' must be a unit quaternion (w x y z), its norm is 1.27 -->
<scene version="1">
  <obstacles>
    <capsule name="c" quaternion="0.9 0.9 0 0" radius="0.1" half-length="1"/>
  </obstacles>
</scene>
