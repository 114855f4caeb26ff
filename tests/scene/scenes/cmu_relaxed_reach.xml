<?xml version="1.0" encoding="UTF-8"?>
<!-- CMU 01_03.bvh (assimp-testmodels) with the default initial posture: its
     rest pose is a T-pose with the thighs 20 deg out, which the default
     relaxes (arms down, legs under the hips, feet level on the floor).
     rig_reach_test.cc adds the tasks. -->
<scene version="1" name="cmu_relaxed_reach">
  <character name="cmu" asset="${assimp_models}/BVH/01_03.bvh" scale="0.056444" ground="true">
    <behavior arm="right" file="${resources}/behaviors/tired.xml"/>
    <behavior arm="left" file="${resources}/behaviors/tired.xml" mirror="true"/>
  </character>
</scene>
