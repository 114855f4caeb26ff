<!-- expect: 4: <limb> needs three different joints for base, mid and end -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <limb kind="right-arm" base="B_UpperArm_Right" mid="B_UpperArm_Right" end="B_Hand_Right"/>
  </character>
</scene>
