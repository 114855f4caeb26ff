<!-- expect: 4: <limb> 'end-offset': each value must be in [-1000, 1000] m, got '5000' -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <limb kind="right-arm" base="B_UpperArm_Right" mid="B_ForeArm_Right" end="B_Hand_Right" end-offset="0 5000 0"/>
  </character>
</scene>
