<!-- expect: 3: character 'a' needs <limb kind="right-arm" base=... mid=... end=...> (guess-limbs is false) -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X" guess-limbs="false"/>
</scene>
