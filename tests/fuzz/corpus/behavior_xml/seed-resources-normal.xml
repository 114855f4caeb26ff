<?xml version="1.0" encoding="UTF-8"?>
<!--
  The 'normal' behavior of the paper's Figure 10(a): the engine's default
  right-arm behavior (engine/src/default_character.cc, as of this file),
  values rounded to 0.01 deg.

  A body behavior (paper "Body Control", eq. 8): key postures attached to
  swings of the right shoulder, blended barycentrically in the swing-plane
  triangulation. docs/scene_format.md describes every element.

  Swing plane of the right arm (degrees, canonical shoulder frame): x > 0
  lowers the arm, y > 0 brings it forward; (0, 0) is the arm held out to the
  right, (0, 90) straight ahead. Joint names are roles (the default
  character's joint names; limb_guess.h maps them onto any rig). Values:
  translations in metres in the body frame (x left, y up, z forward); ball
  joints (swing x, swing y, twist) in degrees in the joint's canonical frame,
  for the spine, neck and head x forward, y left, z up the bone: swing y > 0
  leans forward, swing x > 0 bends to the right, twist > 0 turns to the left.
  Right clavicle: swing x < 0 raises it, swing y > 0 draws it forward.
-->
<behavior name="normal" arm="right" angles="degrees">
  <!-- f_weight(d) = k d^2 / a^2 (paper "Overall Method"); a: the arm in full extension. -->
  <weight kind="quadratic" k="0.8"/>
  <layout>
    <joint name="pelvis.translation" type="root_translation"/>
    <joint name="pelvis" type="ball"/>
    <joint name="spine_01" type="ball"/>
    <joint name="spine_02" type="ball"/>
    <joint name="spine_03" type="ball"/>
    <joint name="neck" type="ball"/>
    <joint name="head" type="ball"/>
    <joint name="clavicle_r" type="ball"/>
    <joint name="clavicle_l" type="ball"/>
  </layout>
  <!-- frame key: high and behind -->
  <frame-key corner="0">
    <joint name="pelvis.translation" values="0 0 0"/>
    <joint name="pelvis" values="0 0 -3.44"/>
    <joint name="spine_01" values="-1.72 0 -6.88"/>
    <joint name="spine_02" values="-1.72 0 -6.88"/>
    <joint name="spine_03" values="-1.72 0 -6.88"/>
    <joint name="neck" values="0 0 -2.86"/>
    <joint name="head" values="0 0 -2.86"/>
    <joint name="clavicle_r" values="-14.32 -5.73 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </frame-key>
  <!-- frame key: low and behind -->
  <frame-key corner="1">
    <joint name="pelvis.translation" values="-0.04 -0.14 -0.02"/>
    <joint name="pelvis" values="2.86 2.29 -2.29"/>
    <joint name="spine_01" values="5.73 2.86 -4.58"/>
    <joint name="spine_02" values="5.73 2.86 -4.58"/>
    <joint name="spine_03" values="5.73 2.86 -4.58"/>
    <joint name="neck" values="-2.86 0 0"/>
    <joint name="head" values="-2.86 0 0"/>
    <joint name="clavicle_r" values="2.86 -2.86 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </frame-key>
  <!-- frame key: low and in front -->
  <frame-key corner="2">
    <joint name="pelvis.translation" values="0 -0.16 -0.09"/>
    <joint name="pelvis" values="0 9.17 3.44"/>
    <joint name="spine_01" values="1.72 10.31 4.58"/>
    <joint name="spine_02" values="1.72 10.31 4.58"/>
    <joint name="spine_03" values="1.72 10.31 4.58"/>
    <joint name="neck" values="0 -5.73 0"/>
    <joint name="head" values="0 -5.73 0"/>
    <joint name="clavicle_r" values="0 10.31 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </frame-key>
  <!-- frame key: high and in front -->
  <frame-key corner="3">
    <joint name="pelvis.translation" values="0 0 0.01"/>
    <joint name="pelvis" values="0 0 2.29"/>
    <joint name="spine_01" values="-1.15 -1.15 4.58"/>
    <joint name="spine_02" values="-1.15 -1.15 4.58"/>
    <joint name="spine_03" values="-1.15 -1.15 4.58"/>
    <joint name="neck" values="0 1.72 0"/>
    <joint name="head" values="0 1.72 0"/>
    <joint name="clavicle_r" values="-14.32 10.31 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </frame-key>
  <!-- side, horizontal: the arm alone -->
  <key swing="0 0">
    <joint name="pelvis.translation" values="0 0 0"/>
    <joint name="pelvis" values="0 0 0"/>
    <joint name="spine_01" values="0 0 0"/>
    <joint name="spine_02" values="0 0 0"/>
    <joint name="spine_03" values="0 0 0"/>
    <joint name="neck" values="0 0 0"/>
    <joint name="head" values="0 0 0"/>
    <joint name="clavicle_r" values="0 0 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
  <!-- forward: lean in a little, turn the right shoulder forward -->
  <key swing="0 90">
    <joint name="pelvis.translation" values="0 -0.02 -0.03"/>
    <joint name="pelvis" values="0 2.86 2.29"/>
    <joint name="spine_01" values="0 4.01 4.01"/>
    <joint name="spine_02" values="0 4.01 4.01"/>
    <joint name="spine_03" values="0 4.01 4.01"/>
    <joint name="neck" values="0 -2.29 0"/>
    <joint name="head" values="0 -2.29 0"/>
    <joint name="clavicle_r" values="0 8.59 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
  <!-- across the body (forward-left) -->
  <key swing="0 125">
    <joint name="pelvis.translation" values="0 -0.02 -0.03"/>
    <joint name="pelvis" values="0 2.86 4.58"/>
    <joint name="spine_01" values="0 4.01 8.02"/>
    <joint name="spine_02" values="0 4.01 8.02"/>
    <joint name="spine_03" values="0 4.01 8.02"/>
    <joint name="neck" values="0 -2.29 2.86"/>
    <joint name="head" values="0 -2.29 2.86"/>
    <joint name="clavicle_r" values="0 12.61 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
  <!-- behind: turn the right shoulder back -->
  <key swing="0 -75">
    <joint name="pelvis.translation" values="0 0 0"/>
    <joint name="pelvis" values="0 0 -3.44"/>
    <joint name="spine_01" values="0 0 -6.88"/>
    <joint name="spine_02" values="0 0 -6.88"/>
    <joint name="spine_03" values="0 0 -6.88"/>
    <joint name="neck" values="0 0 -2.86"/>
    <joint name="head" values="0 0 -2.86"/>
    <joint name="clavicle_r" values="0 -5.73 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
  <!-- the relaxed hand of the engine's initial pose (arm 70 deg down, 10 deg
       forward, elbow bent 15 deg): the body at rest, so a reach that starts
       from the relaxed arm starts from p_init -->
  <key swing="69.048038367183878 20.605752967425417">
    <joint name="pelvis.translation" values="0 0 0"/>
    <joint name="pelvis" values="0 0 0"/>
    <joint name="spine_01" values="0 0 0"/>
    <joint name="spine_02" values="0 0 0"/>
    <joint name="spine_03" values="0 0 0"/>
    <joint name="neck" values="0 0 0"/>
    <joint name="head" values="0 0 0"/>
    <joint name="clavicle_r" values="0 0 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
  <!-- low at the side, beyond the hanging arm: bend to the right, drop the
       pelvis (the knees bend) -->
  <key swing="98 0">
    <joint name="pelvis.translation" values="-0.04 -0.12 -0.03"/>
    <joint name="pelvis" values="2.86 2.29 0"/>
    <joint name="spine_01" values="5.73 2.86 0"/>
    <joint name="spine_02" values="5.73 2.86 0"/>
    <joint name="spine_03" values="5.73 2.86 0"/>
    <joint name="neck" values="-2.86 0 0"/>
    <joint name="head" values="-2.86 0 0"/>
    <joint name="clavicle_r" values="2.86 0 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
  <!-- low in front: hips back and down, lean forward -->
  <key swing="55 60">
    <joint name="pelvis.translation" values="0 -0.14 -0.08"/>
    <joint name="pelvis" values="0 8.02 2.29"/>
    <joint name="spine_01" values="1.15 9.17 2.86"/>
    <joint name="spine_02" values="1.15 9.17 2.86"/>
    <joint name="spine_03" values="1.15 9.17 2.86"/>
    <joint name="neck" values="0 -5.73 0"/>
    <joint name="head" values="0 -5.73 0"/>
    <joint name="clavicle_r" values="0 8.59 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
  <!-- high at the side: raise the clavicle, bend a little to the left -->
  <key swing="-75 0">
    <joint name="pelvis.translation" values="0 0 0"/>
    <joint name="pelvis" values="0 0 0"/>
    <joint name="spine_01" values="-1.72 0 0"/>
    <joint name="spine_02" values="-1.72 0 0"/>
    <joint name="spine_03" values="-1.72 0 0"/>
    <joint name="neck" values="0 0 0"/>
    <joint name="head" values="0 0 0"/>
    <joint name="clavicle_r" values="-17.19 0 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
  <!-- high in front: raise and draw the clavicle forward, lean back a little -->
  <key swing="-55 60">
    <joint name="pelvis.translation" values="0 0 0.01"/>
    <joint name="pelvis" values="0 0 1.15"/>
    <joint name="spine_01" values="0 -1.15 2.86"/>
    <joint name="spine_02" values="0 -1.15 2.86"/>
    <joint name="spine_03" values="0 -1.15 2.86"/>
    <joint name="neck" values="0 1.72 0"/>
    <joint name="head" values="0 1.72 0"/>
    <joint name="clavicle_r" values="-14.32 6.88 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
</behavior>
