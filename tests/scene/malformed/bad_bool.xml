<!-- expect: 3: <character> 'ground': expected 'true' or 'false', got 'yes' -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X" ground="yes"/>
</scene>
