<!-- expect: 4: <limb> 'base': joint 'B_Shoulder_Right' is not in the skeleton of character 'a' -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <limb kind="right-arm" base="B_Shoulder_Right" mid="B_ForeArm_Right" end="B_Hand_Right"/>
  </character>
</scene>
