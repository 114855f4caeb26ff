<?xml version="1.0" encoding="UTF-8"?>
<!--
  The paper's Figure 10: whole-body postures as a function of the right
  hand's target, with three behaviors side by side on the built-in character:
    (a) "normal" (resources/behaviors/normal.xml),
    (b) "tired" (tired.xml),
    (c) one that also moves the head and the left arm (head_left_arm.xml),
        applied to an initial posture with the legs slightly apart.
  Each reaches the same three targets (low in front, high in front with the
  hand pointing forward, across the body), given in its own frame.
-->
<scene version="1" name="figure10">
  <character name="normal" asset="builtin:default">
    <placement position="-1.2 0 0"/>
    <!-- Soft knees (10 degrees, feet level, the pelvis lowered to keep them
         on the floor): a straight leg cannot follow the pelvis forward. -->
    <initial-posture from="default">
      <limb kind="right-leg" config="0 -5 0 10 0 0 -5"/>
      <limb kind="left-leg" config="0 -5 0 10 0 0 -5"/>
      <joint name="pelvis.translation" values="0 -0.0032 0"/>
    </initial-posture>
    <behavior arm="right" file="${resources}/behaviors/normal.xml"/>
  </character>
  <character name="tired" asset="builtin:default">
    <placement position="0 0 0"/>
    <!-- Soft knees (10 degrees, feet level, the pelvis lowered to keep them
         on the floor): a straight leg cannot follow the pelvis forward. -->
    <initial-posture from="default">
      <limb kind="right-leg" config="0 -5 0 10 0 0 -5"/>
      <limb kind="left-leg" config="0 -5 0 10 0 0 -5"/>
      <joint name="pelvis.translation" values="0 -0.0032 0"/>
    </initial-posture>
    <behavior arm="right" file="${resources}/behaviors/tired.xml"/>
  </character>
  <character name="head_left_arm" asset="builtin:default">
    <placement position="1.2 0 0"/>
    <!-- Legs 8 degrees apart each, soft knees, feet level, the pelvis lowered
         by the height the feet would rise. -->
    <initial-posture from="default">
      <limb kind="right-leg" config="8 -5 0 10 0 -8 -5"/>
      <limb kind="left-leg" config="-8 -5 0 10 0 8 -5"/>
      <joint name="pelvis.translation" values="0 -0.0114 0"/>
    </initial-posture>
    <behavior arm="right" file="${resources}/behaviors/head_left_arm.xml"/>
  </character>

  <tasks>
    <reach character="normal" space="character" hand="right" position="-0.28 0.88 0.35" start="0.3" duration="1.2"/>
    <reach character="normal" space="character" hand="right" position="-0.10 1.85 0.35" euler="-30 0 0" start="2.3" duration="1.2"/>
    <reach character="normal" space="character" hand="right" position="0.20 1.20 0.40" start="4.3" duration="1.2" hold="1.0"/>

    <reach character="tired" space="character" hand="right" position="-0.28 0.88 0.35" start="0.3" duration="1.2"/>
    <reach character="tired" space="character" hand="right" position="-0.10 1.85 0.35" euler="-30 0 0" start="2.3" duration="1.2"/>
    <reach character="tired" space="character" hand="right" position="0.20 1.20 0.40" start="4.3" duration="1.2" hold="1.0"/>

    <reach character="head_left_arm" space="character" hand="right" position="-0.28 0.88 0.35" start="0.3" duration="1.2"/>
    <reach character="head_left_arm" space="character" hand="right" position="-0.10 1.85 0.35" euler="-30 0 0" start="2.3" duration="1.2"/>
    <reach character="head_left_arm" space="character" hand="right" position="0.20 1.20 0.40" start="4.3" duration="1.2" hold="1.0"/>
  </tasks>

  <camera eye="0 1.5 4.2" target="0 1.0 0" up="0 1 0" fov="45"/>
  <output width="1280" height="540" fps="30" duration="7"/>
</scene>
