<!-- expect: 3: <character> 'forward': each value must be in [-100000, 100000], got '1e200' -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X" forward="1e200 0 0"/>
</scene>
