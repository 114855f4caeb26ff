<!-- expect: 5: the right-leg is already mapped at line 4 -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <limb kind="right-leg" base="B_Hip_Right" mid="B_Knee_Right" end="B_Ankle_Right"/>
    <limb kind="right-leg" base="B_Hip_Right" mid="B_Knee_Right" end="B_Ankle_Right"/>
  </character>
</scene>
