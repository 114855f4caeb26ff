<!-- expect: 4: <body-parts fit="mesh">: character 'a' has no skinned mesh; use fit="skeleton" -->
<scene version="1">
  <character name="a" asset="${assimp_models}/BVH/01_01.bvh" scale="0.056444">
    <body-parts fit="mesh"/>
  </character>
</scene>
