<!-- expect: 4: the built-in character's limbs are fixed; <limb> is for assets -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <limb kind="right-arm" base="upperarm_r" mid="lowerarm_r" end="hand_r"/>
  </character>
</scene>
