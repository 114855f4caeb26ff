<!-- expect: 5: <limits> 'base-twist' needs min <= max, got 40 -40 -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <limb kind="right-arm" base="B_UpperArm_Right" mid="B_ForeArm_Right" end="B_Hand_Right">
      <limits base-twist="40 -40"/>
    </limb>
  </character>
</scene>
