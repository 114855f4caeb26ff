<!-- expect: 4: <alias> 'role': 'chest' is not a role; roles are: pelvis, spine_01 -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <alias role="chest" joint="B_Spine3"/>
  </character>
</scene>
