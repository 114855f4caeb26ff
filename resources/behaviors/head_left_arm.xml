<?xml version="1.0" encoding="UTF-8"?>
<!--
  The behavior of the paper's Figure 10(c), which also moves the head and
  the left arm: the normal body, the head turning toward the target and the
  left arm swinging back or out to balance the reach.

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
<behavior name="head_left_arm" arm="right" angles="degrees">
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
    <!-- The left arm: shoulder (v0 v1 v2) and elbow (v3 v4), canonical limb values. -->
    <joint name="upperarm_l" type="ball"/>
    <joint name="lowerarm_l" type="euler2"/>
  </layout>
  <!-- The frame keys keep the left arm down at the side (the default initial
       posture's arm), not in the zero (T-pose) posture. -->
  <neutral>
    <joint name="upperarm_l" values="-70 10 0"/>
    <joint name="lowerarm_l" values="15 0"/>
  </neutral>
  <!-- frame key: high and behind; the head looks, the left arm balances -->
  <frame-key corner="0">
    <joint name="pelvis.translation" values="0 0 0"/>
    <joint name="pelvis" values="0 0 -3.44"/>
    <joint name="spine_01" values="-1.72 0 -6.88"/>
    <joint name="spine_02" values="-1.72 0 -6.88"/>
    <joint name="spine_03" values="-1.72 0 -6.88"/>
    <joint name="neck" values="0 -12 -24.86"/>
    <joint name="head" values="0 -12 -24.86"/>
    <joint name="clavicle_r" values="-14.32 -5.73 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
    <joint name="upperarm_l" values="-72 20 0"/>
    <joint name="lowerarm_l" values="18 0"/>
  </frame-key>
  <!-- frame key: low and behind; the head looks, the left arm balances -->
  <frame-key corner="1">
    <joint name="pelvis.translation" values="-0.04 -0.14 -0.02"/>
    <joint name="pelvis" values="2.86 2.29 -2.29"/>
    <joint name="spine_01" values="5.73 2.86 -4.58"/>
    <joint name="spine_02" values="5.73 2.86 -4.58"/>
    <joint name="spine_03" values="5.73 2.86 -4.58"/>
    <joint name="neck" values="-2.86 14 -22"/>
    <joint name="head" values="-2.86 14 -22"/>
    <joint name="clavicle_r" values="2.86 -2.86 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
    <joint name="upperarm_l" values="-62 15 0"/>
    <joint name="lowerarm_l" values="15 0"/>
  </frame-key>
  <!-- frame key: low and in front; the head looks, the left arm balances -->
  <frame-key corner="2">
    <joint name="pelvis.translation" values="0 -0.16 -0.09"/>
    <joint name="pelvis" values="0 9.17 3.44"/>
    <joint name="spine_01" values="1.72 10.31 4.58"/>
    <joint name="spine_02" values="1.72 10.31 4.58"/>
    <joint name="spine_03" values="1.72 10.31 4.58"/>
    <joint name="neck" values="0 11.27 -5"/>
    <joint name="head" values="0 11.27 -5"/>
    <joint name="clavicle_r" values="0 10.31 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
    <joint name="upperarm_l" values="-52 -25 0"/>
    <joint name="lowerarm_l" values="15 0"/>
  </frame-key>
  <!-- frame key: high and in front; the head looks, the left arm balances -->
  <frame-key corner="3">
    <joint name="pelvis.translation" values="0 0 0.01"/>
    <joint name="pelvis" values="0 0 2.29"/>
    <joint name="spine_01" values="-1.15 -1.15 4.58"/>
    <joint name="spine_02" values="-1.15 -1.15 4.58"/>
    <joint name="spine_03" values="-1.15 -1.15 4.58"/>
    <joint name="neck" values="0 -12.28 -5"/>
    <joint name="head" values="0 -12.28 -5"/>
    <joint name="clavicle_r" values="-14.32 10.31 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
    <joint name="upperarm_l" values="-68 0 0"/>
    <joint name="lowerarm_l" values="20 0"/>
  </frame-key>
  <!-- side, horizontal: the arm alone; the head looks, the left arm balances -->
  <key swing="0 0">
    <joint name="pelvis.translation" values="0 0 0"/>
    <joint name="pelvis" values="0 0 0"/>
    <joint name="spine_01" values="0 0 0"/>
    <joint name="spine_02" values="0 0 0"/>
    <joint name="spine_03" values="0 0 0"/>
    <joint name="neck" values="0 0 -15"/>
    <joint name="head" values="0 0 -15"/>
    <joint name="clavicle_r" values="0 0 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
    <joint name="upperarm_l" values="-70 10 0"/>
    <joint name="lowerarm_l" values="15 0"/>
  </key>
  <!-- forward: lean in a little, turn the right shoulder forward; the head looks, the left arm balances -->
  <key swing="0 90">
    <joint name="pelvis.translation" values="0 -0.02 -0.03"/>
    <joint name="pelvis" values="0 2.86 2.29"/>
    <joint name="spine_01" values="0 4.01 4.01"/>
    <joint name="spine_02" values="0 4.01 4.01"/>
    <joint name="spine_03" values="0 4.01 4.01"/>
    <joint name="neck" values="0 0.71 0"/>
    <joint name="head" values="0 0.71 0"/>
    <joint name="clavicle_r" values="0 8.59 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
    <joint name="upperarm_l" values="-68 -12 0"/>
    <joint name="lowerarm_l" values="22 0"/>
  </key>
  <!-- across the body (forward-left); the head looks, the left arm balances -->
  <key swing="0 125">
    <joint name="pelvis.translation" values="0 -0.02 -0.03"/>
    <joint name="pelvis" values="0 2.86 4.58"/>
    <joint name="spine_01" values="0 4.01 8.02"/>
    <joint name="spine_02" values="0 4.01 8.02"/>
    <joint name="spine_03" values="0 4.01 8.02"/>
    <joint name="neck" values="0 0.71 12.86"/>
    <joint name="head" values="0 0.71 12.86"/>
    <joint name="clavicle_r" values="0 12.61 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
    <joint name="upperarm_l" values="-55 -18 0"/>
    <joint name="lowerarm_l" values="25 0"/>
  </key>
  <!-- behind: turn the right shoulder back; the head looks, the left arm balances -->
  <key swing="0 -75">
    <joint name="pelvis.translation" values="0 0 0"/>
    <joint name="pelvis" values="0 0 -3.44"/>
    <joint name="spine_01" values="0 0 -6.88"/>
    <joint name="spine_02" values="0 0 -6.88"/>
    <joint name="spine_03" values="0 0 -6.88"/>
    <joint name="neck" values="0 0 -24.86"/>
    <joint name="head" values="0 0 -24.86"/>
    <joint name="clavicle_r" values="0 -5.73 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
    <joint name="upperarm_l" values="-70 25 0"/>
    <joint name="lowerarm_l" values="20 0"/>
  </key>
  <!-- the relaxed hand of the default initial pose (arm 70 deg down, 10 deg
       forward, elbow bent 15 deg): the body at rest, the head straight and
       the left arm down as in p_init, so a reach that starts from the
       relaxed arm starts from p_init -->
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
    <joint name="upperarm_l" values="-70 10 0"/>
    <joint name="lowerarm_l" values="15 0"/>
  </key>
  <!-- low at the side, beyond the hanging arm: bend to the right, drop the
       pelvis (the knees bend); the head looks, the left arm balances -->
  <key swing="98 0">
    <joint name="pelvis.translation" values="-0.04 -0.12 -0.03"/>
    <joint name="pelvis" values="2.86 2.29 0"/>
    <joint name="spine_01" values="5.73 2.86 0"/>
    <joint name="spine_02" values="5.73 2.86 0"/>
    <joint name="spine_03" values="5.73 2.86 0"/>
    <joint name="neck" values="-2.86 14 -12"/>
    <joint name="head" values="-2.86 14 -12"/>
    <joint name="clavicle_r" values="2.86 0 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
    <joint name="upperarm_l" values="-58 0 0"/>
    <joint name="lowerarm_l" values="10 0"/>
  </key>
  <!-- low in front: hips back and down, lean forward; the head looks, the left arm balances -->
  <key swing="55 60">
    <joint name="pelvis.translation" values="0 -0.14 -0.08"/>
    <joint name="pelvis" values="0 8.02 2.29"/>
    <joint name="spine_01" values="1.15 9.17 2.86"/>
    <joint name="spine_02" values="1.15 9.17 2.86"/>
    <joint name="spine_03" values="1.15 9.17 2.86"/>
    <joint name="neck" values="0 11.27 -5"/>
    <joint name="head" values="0 11.27 -5"/>
    <joint name="clavicle_r" values="0 8.59 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
    <joint name="upperarm_l" values="-52 -25 0"/>
    <joint name="lowerarm_l" values="15 0"/>
  </key>
  <!-- high at the side: raise the clavicle, bend a little to the left; the head looks, the left arm balances -->
  <key swing="-75 0">
    <joint name="pelvis.translation" values="0 0 0"/>
    <joint name="pelvis" values="0 0 0"/>
    <joint name="spine_01" values="-1.72 0 0"/>
    <joint name="spine_02" values="-1.72 0 0"/>
    <joint name="spine_03" values="-1.72 0 0"/>
    <joint name="neck" values="0 -12 -12"/>
    <joint name="head" values="0 -12 -12"/>
    <joint name="clavicle_r" values="-17.19 0 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
    <joint name="upperarm_l" values="-72 10 0"/>
    <joint name="lowerarm_l" values="15 0"/>
  </key>
  <!-- high in front: raise and draw the clavicle forward, lean back a little; the head looks, the left arm balances -->
  <key swing="-55 60">
    <joint name="pelvis.translation" values="0 0 0.01"/>
    <joint name="pelvis" values="0 0 1.15"/>
    <joint name="spine_01" values="0 -1.15 2.86"/>
    <joint name="spine_02" values="0 -1.15 2.86"/>
    <joint name="spine_03" values="0 -1.15 2.86"/>
    <joint name="neck" values="0 -12.28 -5"/>
    <joint name="head" values="0 -12.28 -5"/>
    <joint name="clavicle_r" values="-14.32 6.88 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
    <joint name="upperarm_l" values="-68 0 0"/>
    <joint name="lowerarm_l" values="20 0"/>
  </key>
</behavior>
