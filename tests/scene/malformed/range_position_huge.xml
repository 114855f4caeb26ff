<!-- expect: 4: <sphere> 'position': each value must be in [-100000, 100000] m, got '1e308' -->
<scene version="1">
  <obstacles>
    <sphere name="s" position="0 1e308 0" radius="1"/>
  </obstacles>
</scene>
