<!-- expect: 3: <character> 'forward' must be a direction perpendicular to up (0 1 0), got 0 1 0 -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X" forward="0 1 0"/>
</scene>
