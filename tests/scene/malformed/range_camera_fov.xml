<!-- expect: 3: <camera> 'fov' must be in (0, 180) degrees, got '180' -->
<scene version="1">
  <camera fov="180"/>
</scene>
