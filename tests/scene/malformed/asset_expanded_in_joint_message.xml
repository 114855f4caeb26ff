<!-- expect: 4: <limb> 'mid': joint 'B_Elbow_Right' is not in the skeleton of character 'a' (/usr/share/assimp/models/X/BCN_Epileptic.X) -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <limb kind="right-arm" base="B_UpperArm_Right" mid="B_Elbow_Right" end="B_Hand_Right"/>
  </character>
</scene>
