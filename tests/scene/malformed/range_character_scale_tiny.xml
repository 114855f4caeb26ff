<!-- expect: 3: <character> 'scale' must be in [1e-06, 1000000], got '1e-300' -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X" scale="1e-300"/>
</scene>
