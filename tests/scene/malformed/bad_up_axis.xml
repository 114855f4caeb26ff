<!-- expect: 3: <character> 'up' must be one of 'y', 'z', got 'x' -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X" up="x"/>
</scene>
