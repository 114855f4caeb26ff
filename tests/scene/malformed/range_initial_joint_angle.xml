<!-- expect: 5: <joint> 'values': each value must be in [-360, 360] degrees, got '500' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <initial-posture>
      <joint name="spine_01" type="ball" values="0 500 0"/>
    </initial-posture>
  </character>
</scene>
