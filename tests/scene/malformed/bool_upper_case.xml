<!-- expect: 3: <character> 'guess-limbs': expected 'true' or 'false', got 'TRUE' -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X" guess-limbs="TRUE"/>
</scene>
