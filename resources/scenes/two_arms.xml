<?xml version="1.0" encoding="UTF-8"?>
<!--
  Two-arm reaching (`reach two-arms`): the built-in character at a table
  reaches with both hands at once. Each hand's behavior gives a body
  posture; the engine merges the two (two_arm.h) with the handedness weight
  and takes the larger f_weight, so the body leans for whichever hand needs
  it more. The table and the two objects on it are obstacles: the arms'
  swivel search keeps the forearms off them.
-->
<scene version="1" name="two_arms">
  <character name="hero" asset="builtin:default" right-weight="0.5">
    <!-- Soft knees (as in figure10.xml): a straight leg cannot follow the
         pelvis forward. -->
    <initial-posture from="default">
      <limb kind="right-leg" config="0 -5 0 10 0 0 -5"/>
      <limb kind="left-leg" config="0 -5 0 10 0 0 -5"/>
      <joint name="pelvis.translation" values="0 -0.0032 0"/>
    </initial-posture>
    <behavior arm="right" file="${resources}/behaviors/normal.xml"/>
    <behavior arm="left" file="${resources}/behaviors/normal.xml" mirror="true"/>
  </character>

  <obstacles>
    <!-- Top at 0.74 m, front edge 0.30 m ahead of the character. -->
    <box name="table" position="0 0.37 0.60" half-extents="0.50 0.37 0.30"/>
    <box name="crate" position="0.28 0.84 0.66" half-extents="0.10 0.10 0.10"/>
    <sphere name="ball" position="-0.30 0.80 0.70" radius="0.06"/>
  </obstacles>

  <tasks>
    <!-- Both hands over the table's front edge. -->
    <reach hand="right" position="-0.22 0.92 0.42" start="0.3" duration="1.1"/>
    <reach hand="left" position="0.22 0.92 0.42" start="0.3" duration="1.1"/>
    <!-- The right hand up and out, the left one over the crate. -->
    <reach hand="right" position="-0.32 1.55 0.35" start="1.9" duration="1.1"/>
    <reach hand="left" position="0.26 1.04 0.58" start="1.9" duration="1.2"/>
    <!-- Both in front of the chest, as if holding something between them. -->
    <reach hand="right" position="-0.10 1.20 0.40" start="3.5" duration="1.0" hold="0.8"/>
    <reach hand="left" position="0.10 1.20 0.40" start="3.5" duration="1.0" hold="0.8"/>
  </tasks>

  <camera eye="1.1 2.3 2.3" target="0 1.0 0.25" up="0 1 0" fov="45"/>
  <output width="960" height="540" fps="30" duration="5.6"/>
</scene>
