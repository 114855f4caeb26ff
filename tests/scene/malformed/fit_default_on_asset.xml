<!-- expect: 4: fit="default" is the built-in character's; assets take skeleton, mesh or none -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <body-parts fit="default"/>
  </character>
</scene>
