<?xml version="1.0" encoding="UTF-8"?>
<!-- BCN_Epileptic.X (assimp-testmodels) reaching with the shipped behaviors:
     limbs, roles and collision parts from the rig. rig_reach_test.cc adds
     the tasks, placed from the character's own shoulders. -->
<scene version="1" name="bcn_reach">
  <character name="bcn" asset="${assimp_models}/X/BCN_Epileptic.X" ground="true">
    <!-- The pony tail is rigid: leaning back to reach up would press it into
         the upper back, which the body correction would then refuse. -->
    <body-parts fit="mesh">
      <ignore a="B_Spine3" b="B_PTail3"/>
    </body-parts>
    <behavior arm="right" file="${resources}/behaviors/normal.xml"/>
    <behavior arm="left" file="${resources}/behaviors/normal.xml" mirror="true"/>
  </character>
</scene>
