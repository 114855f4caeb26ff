<!-- expect: 5: <limits> 'base-twist': each value must be in [-360, 360] degrees, got '400' -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <limb kind="right-arm" base="B_UpperArm_Right" mid="B_ForeArm_Right" end="B_Hand_Right">
      <limits base-twist="-90 400"/>
    </limb>
  </character>
</scene>
