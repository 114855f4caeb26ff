<?xml version="1.0" encoding="UTF-8"?>
<!-- Boxing_Toes.bvh (assimp-testmodels) as a character: a skeleton without a
     mesh in centimetres, two spine joints (Ab, Chest) and collar bones, its
     rest pose a T-pose. The shipped behavior, unchanged, retargets onto its
     spine; the default initial posture relaxes the arms. rig_reach_test.cc
     adds the tasks. -->
<scene version="1" name="boxing_reach">
  <character name="boxer" asset="${assimp_models}/BVH/Boxing_Toes.bvh" scale="0.01" ground="true">
    <behavior arm="right" file="${resources}/behaviors/normal.xml"/>
    <behavior arm="left" file="${resources}/behaviors/normal.xml" mirror="true"/>
  </character>
</scene>
