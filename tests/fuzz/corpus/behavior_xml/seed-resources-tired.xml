<?xml version="1.0" encoding="UTF-8"?>
<!--
  The 'tired' behavior of the paper's Figure 10(b): a slumped body that
  lets the knees bend and the back round, the head hanging and the
  shoulders dropped, more so for low targets.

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
<behavior name="tired" arm="right" angles="degrees">
  <!-- f_weight(d) = k d^2 / a^2 (paper "Overall Method"); a: the arm in full extension. -->
  <weight kind="quadratic" k="0.95"/>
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
  <!-- The frame keys (outside the valid swings) start from this slumped stance. -->
  <neutral>
    <joint name="pelvis.translation" values="0 -0.045 -0.02"/>
    <joint name="pelvis" values="0 1.72 0"/>
    <joint name="spine_01" values="0 4.01 0"/>
    <joint name="spine_02" values="0 4.01 0"/>
    <joint name="spine_03" values="0 4.01 0"/>
    <joint name="neck" values="0 6.88 0"/>
    <joint name="head" values="0 6.88 0"/>
    <joint name="clavicle_r" values="4.58 0 0"/>
    <joint name="clavicle_l" values="4.58 0 0"/>
  </neutral>
  <!-- frame key: high and behind (tired) -->
  <frame-key corner="0">
    <joint name="pelvis.translation" values="0 -0.045 -0.02"/>
    <joint name="pelvis" values="0 1.72 -3.44"/>
    <joint name="spine_01" values="-2.23 2.29 -8.25"/>
    <joint name="spine_02" values="-2.23 2.29 -8.25"/>
    <joint name="spine_03" values="-2.23 2.29 -8.25"/>
    <joint name="neck" values="0 0 -2.86"/>
    <joint name="head" values="0 0 -2.86"/>
    <joint name="clavicle_r" values="-5.44 -6.88 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </frame-key>
  <!-- frame key: low and behind (tired) -->
  <frame-key corner="1">
    <joint name="pelvis.translation" values="-0.06 -0.329 -0.048"/>
    <joint name="pelvis" values="2.86 4.01 -2.29"/>
    <joint name="spine_01" values="7.45 10.89 -5.5"/>
    <joint name="spine_02" values="7.45 10.89 -5.5"/>
    <joint name="spine_03" values="7.45 10.89 -5.5"/>
    <joint name="neck" values="-2.86 9.74 0"/>
    <joint name="head" values="-2.86 9.74 0"/>
    <joint name="clavicle_r" values="6.59 -3.44 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </frame-key>
  <!-- frame key: low and in front (tired) -->
  <frame-key corner="2">
    <joint name="pelvis.translation" values="0 -0.361 -0.146"/>
    <joint name="pelvis" values="0 10.89 3.44"/>
    <joint name="spine_01" values="2.23 21.31 5.5"/>
    <joint name="spine_02" values="2.23 21.31 5.5"/>
    <joint name="spine_03" values="2.23 21.31 5.5"/>
    <joint name="neck" values="0 4.01 0"/>
    <joint name="head" values="0 4.01 0"/>
    <joint name="clavicle_r" values="4.58 12.38 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </frame-key>
  <!-- frame key: high and in front (tired) -->
  <frame-key corner="3">
    <joint name="pelvis.translation" values="0 -0.045 -0.006"/>
    <joint name="pelvis" values="0 1.72 2.29"/>
    <joint name="spine_01" values="-1.49 0.69 5.5"/>
    <joint name="spine_02" values="-1.49 0.69 5.5"/>
    <joint name="spine_03" values="-1.49 0.69 5.5"/>
    <joint name="neck" values="0 1.72 0"/>
    <joint name="head" values="0 1.72 0"/>
    <joint name="clavicle_r" values="-5.44 12.38 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </frame-key>
  <!-- side, horizontal: the arm alone (tired) -->
  <key swing="0 0">
    <joint name="pelvis.translation" values="0 -0.045 -0.02"/>
    <joint name="pelvis" values="0 1.72 0"/>
    <joint name="spine_01" values="0 4.01 0"/>
    <joint name="spine_02" values="0 4.01 0"/>
    <joint name="spine_03" values="0 4.01 0"/>
    <joint name="neck" values="0 6.88 0"/>
    <joint name="head" values="0 6.88 0"/>
    <joint name="clavicle_r" values="4.58 0 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
  <!-- forward: lean in a little, turn the right shoulder forward (tired) -->
  <key swing="0 90">
    <joint name="pelvis.translation" values="0 -0.077 -0.062"/>
    <joint name="pelvis" values="0 4.58 2.29"/>
    <joint name="spine_01" values="0 9.63 4.81"/>
    <joint name="spine_02" values="0 9.63 4.81"/>
    <joint name="spine_03" values="0 9.63 4.81"/>
    <joint name="neck" values="0 4.58 0"/>
    <joint name="head" values="0 4.58 0"/>
    <joint name="clavicle_r" values="4.58 10.31 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
  <!-- across the body (forward-left) (tired) -->
  <key swing="0 125">
    <joint name="pelvis.translation" values="0 -0.077 -0.062"/>
    <joint name="pelvis" values="0 4.58 4.58"/>
    <joint name="spine_01" values="0 9.63 9.63"/>
    <joint name="spine_02" values="0 9.63 9.63"/>
    <joint name="spine_03" values="0 9.63 9.63"/>
    <joint name="neck" values="0 4.58 2.86"/>
    <joint name="head" values="0 4.58 2.86"/>
    <joint name="clavicle_r" values="4.58 15.13 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
  <!-- behind: turn the right shoulder back (tired) -->
  <key swing="0 -75">
    <joint name="pelvis.translation" values="0 -0.045 -0.02"/>
    <joint name="pelvis" values="0 1.72 -3.44"/>
    <joint name="spine_01" values="0 4.01 -8.25"/>
    <joint name="spine_02" values="0 4.01 -8.25"/>
    <joint name="spine_03" values="0 4.01 -8.25"/>
    <joint name="neck" values="0 6.88 -2.86"/>
    <joint name="head" values="0 6.88 -2.86"/>
    <joint name="clavicle_r" values="4.58 -6.88 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
  <!-- the relaxed hand of the default initial pose (arm 70 deg down, 10 deg
       forward, elbow bent 15 deg): the body at rest, as p_init has it, so a
       reach that starts from the relaxed arm starts from p_init and the
       slump comes in as the hand leaves it (a slumped key here would drop
       the pelvis u * 4.5 cm in the first tick) (tired) -->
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
       pelvis (the knees bend) (tired) -->
  <key swing="98 0">
    <joint name="pelvis.translation" values="-0.06 -0.297 -0.062"/>
    <joint name="pelvis" values="2.86 4.01 0"/>
    <joint name="spine_01" values="7.45 10.89 0"/>
    <joint name="spine_02" values="7.45 10.89 0"/>
    <joint name="spine_03" values="7.45 10.89 0"/>
    <joint name="neck" values="-2.86 9.74 0"/>
    <joint name="head" values="-2.86 9.74 0"/>
    <joint name="clavicle_r" values="6.59 0 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
  <!-- low in front: hips back and down, lean forward (tired) -->
  <key swing="55 60">
    <joint name="pelvis.translation" values="0 -0.313 -0.132"/>
    <joint name="pelvis" values="0 9.74 2.29"/>
    <joint name="spine_01" values="1.49 18.95 3.44"/>
    <joint name="spine_02" values="1.49 18.95 3.44"/>
    <joint name="spine_03" values="1.49 18.95 3.44"/>
    <joint name="neck" values="0 3.25 0"/>
    <joint name="head" values="0 3.25 0"/>
    <joint name="clavicle_r" values="4.58 10.31 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
  <!-- high at the side: raise the clavicle, bend a little to the left (tired) -->
  <key swing="-75 0">
    <joint name="pelvis.translation" values="0 -0.045 -0.02"/>
    <joint name="pelvis" values="0 1.72 0"/>
    <joint name="spine_01" values="-2.23 2.29 0"/>
    <joint name="spine_02" values="-2.23 2.29 0"/>
    <joint name="spine_03" values="-2.23 2.29 0"/>
    <joint name="neck" values="0 0 0"/>
    <joint name="head" values="0 0 0"/>
    <joint name="clavicle_r" values="-7.45 0 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
  <!-- high in front: raise and draw the clavicle forward, lean back a little (tired) -->
  <key swing="-55 60">
    <joint name="pelvis.translation" values="0 -0.045 -0.006"/>
    <joint name="pelvis" values="0 1.72 1.15"/>
    <joint name="spine_01" values="0 1.15 3.44"/>
    <joint name="spine_02" values="0 1.15 3.44"/>
    <joint name="spine_03" values="0 1.15 3.44"/>
    <joint name="neck" values="0 3.55 0"/>
    <joint name="head" values="0 3.55 0"/>
    <joint name="clavicle_r" values="-5.44 8.25 0"/>
    <joint name="clavicle_l" values="0 0 0"/>
  </key>
</behavior>
