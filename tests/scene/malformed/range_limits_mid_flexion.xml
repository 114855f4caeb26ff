<!-- expect: 5: <limits> 'mid-flexion': each value must be in [0, 180] degrees, got '-10' -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <limb kind="right-arm" base="B_UpperArm_Right" mid="B_ForeArm_Right" end="B_Hand_Right">
      <limits mid-flexion="-10 150"/>
    </limb>
  </character>
</scene>
