<!-- expect: 6: only one <limits> is allowed here; the first is at line 5 -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <limb kind="right-arm" base="B_UpperArm_Right" mid="B_ForeArm_Right" end="B_Hand_Right">
      <limits base-swing="90 90"/>
      <limits end-swing="60 30"/>
    </limb>
  </character>
</scene>
