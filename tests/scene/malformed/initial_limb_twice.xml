<!-- expect: 6: the left-leg is already set -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <initial-posture>
      <limb kind="left-leg" config="0 0 0 10 0 0 0"/>
      <limb kind="left-leg" config="0 0 0 20 0 0 0"/>
    </initial-posture>
  </character>
</scene>
