<!-- expect: 5: role 'spine_02' already has an alias at line 4 -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <alias role="spine_02" joint="B_Spine3"/>
    <alias role="spine_02" joint="B_Spine2"/>
  </character>
</scene>
