<!-- expect: 5: <limb> 'config': expected 7 numbers, got 6 -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <initial-posture>
      <limb kind="left-leg" config="0 0 0 0 0 0"/>
    </initial-posture>
  </character>
</scene>
