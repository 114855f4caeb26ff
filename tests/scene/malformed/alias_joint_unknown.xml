<!-- expect: 4: <alias> 'joint': joint 'B_Spine9' is not in the skeleton of character 'a' -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <alias role="spine_02" joint="B_Spine9"/>
  </character>
</scene>
