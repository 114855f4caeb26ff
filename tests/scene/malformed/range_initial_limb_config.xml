<!-- expect: 5: <limb> 'config': each value must be in [-360, 360] degrees, got '1000' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <initial-posture>
      <limb kind="right-arm" config="0 0 0 1000 0 0 0"/>
    </initial-posture>
  </character>
</scene>
