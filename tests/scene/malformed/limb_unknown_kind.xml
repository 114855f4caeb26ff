<!-- expect: 4: <limb> 'kind' must be one of 'right-arm', 'left-arm', 'right-leg', 'left-leg', got 'tail' -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <limb kind="tail" base="a" mid="b" end="c"/>
  </character>
</scene>
