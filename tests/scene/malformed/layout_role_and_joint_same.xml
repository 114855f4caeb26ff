<!-- expect: 8: behavior joint 'B_Spine1' names the same skeleton joint -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <alias role="spine_01" joint="B_Spine1"/>
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="B_Spine1" type="ball"/>
      </layout>
      <key swing="0 90">
        <joint name="spine_01" values="0 3 0"/>
      </key>
    </behavior>
  </character>
</scene>
