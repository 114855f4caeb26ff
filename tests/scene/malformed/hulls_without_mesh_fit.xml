<!-- expect: 4: <body-parts> 'hulls' needs fit="mesh" -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <body-parts fit="skeleton" hulls="true"/>
  </character>
</scene>
