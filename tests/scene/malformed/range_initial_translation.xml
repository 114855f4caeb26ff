<!-- expect: 5: <joint> 'values': each value must be in [-1000, 1000] m, got '100000' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <initial-posture>
      <joint name="pelvis.translation" values="0 100000 0"/>
    </initial-posture>
  </character>
</scene>
