<?xml version="1.0" encoding="UTF-8"?>
<!--
  The paper's Figure 11: a difficult sequence where the right hand moves from
  behind the back to the front, passing very close to the body: the swivel
  search keeps the elbow and hand clear of the hip and torso (self-collision
  with the built-in character's capsules) and within the joint limits.
-->
<scene version="1" name="figure11">
  <character name="hero" asset="builtin:default">
    <behavior arm="right" file="${resources}/behaviors/normal.xml"/>
  </character>

  <tasks>
    <!-- Behind the back, at the right of the lower back. -->
    <reach hand="right" position="-0.24 1.02 -0.17" start="0.2" duration="1.2"/>
    <!-- Along the right hip, a few centimetres from it. -->
    <reach hand="right" position="-0.27 0.98 0.0" start="1.8" duration="1.0"/>
    <!-- In front of the belly. -->
    <reach hand="right" position="-0.08 1.05 0.30" start="3.0" duration="1.0" hold="1.0"/>
  </tasks>

  <camera eye="-2.2 1.4 1.2" target="0 1.0 0" up="0 1 0" fov="40"/>
  <output fps="30" duration="5.5"/>
</scene>
