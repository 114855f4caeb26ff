<?xml version="1.0" encoding="UTF-8"?>
<!-- CMU 01_01.bvh (assimp-testmodels) as a character: a skeleton without a
     mesh, in CMU units (1/0.45 inch), its initial posture from frame 0 of the
     motion (standing on the floor at the origin) with the arms put down and
     soft knees (a straight leg cannot follow the pelvis). rig_reach_test.cc
     adds the tasks. -->
<scene version="1" name="cmu_reach">
  <character name="cmu" asset="${assimp_models}/BVH/01_01.bvh" scale="0.056444" ground="true">
    <initial-posture from="frame" frame="0">
      <limb kind="right-arm" config="70 10 0 15 0 0 0"/>
      <limb kind="left-arm" config="-70 10 0 15 0 0 0"/>
      <limb kind="right-leg" config="3 -5 0 10 0 -3 -5"/>
      <limb kind="left-leg" config="-3 -5 0 10 0 3 -5"/>
      <joint name="pelvis.translation" values="0 -0.0032 0"/>
    </initial-posture>
    <behavior arm="right" file="${resources}/behaviors/tired.xml"/>
    <behavior arm="left" file="${resources}/behaviors/tired.xml" mirror="true"/>
  </character>
</scene>
