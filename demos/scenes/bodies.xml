<?xml version="1.0" encoding="UTF-8"?>
<!--
  Bodies of the physics world around the default scene's table: a book
  dropped on the table, an orange rolled across it, a stack of crates and a
  rolling pin on the floor, a static wedge and a ramp (a mesh), and a bar
  swept on a path past the right arm while it reaches over the table. The
  arm's swivel search meets every body where it is each frame; the body's
  legs and arms push what comes at them. `reach run` lists where each body
  came to rest.
-->
<scene version="1" name="bodies">
  <character name="bcn" asset="${assimp_models}/X/BCN_Epileptic.X" ground="true"
             fallback="builtin:default">
    <placement position="0 0 0.15"/>
    <body-parts fit="mesh">
      <ignore a="B_Spine3" b="B_PTail3"/>
    </body-parts>
    <behavior arm="right" file="${resources}/behaviors/normal.xml"/>
    <behavior arm="left" file="${resources}/behaviors/normal.xml" mirror="true"/>
  </character>

  <obstacles>
    <mesh name="room" file="${resources}/meshes/environment.obj" closed="true"/>
  </obstacles>

  <physics rate="240" friction="0.6"/>
  <bodies>
    <!-- The room has no floor of its own. -->
    <body name="floor" motion="static" ground="true" position="0 -0.05 0.7">
      <box half-extents="2.5 0.05 2.7"/>
    </body>
    <body name="book" mass="0.8" friction="0.5" position="0.42 1.15 0.92" euler="12 25 -8">
      <box half-extents="0.09 0.02 0.12"/>
    </body>
    <body name="orange" mass="0.2" rolling-friction="0.001" position="-0.50 0.79 0.95"
          velocity="0.7 0 0">
      <sphere radius="0.04"/>
    </body>
    <body name="crate1" mass="1.5" position="0.95 0.1 0.1"><box half-extents="0.1 0.1 0.1"/></body>
    <body name="crate2" mass="1.5" position="0.96 0.3 0.11" euler="0 15 0"><box half-extents="0.1 0.1 0.1"/></body>
    <body name="crate3" mass="1.5" position="0.94 0.5 0.1" euler="0 -10 0"><box half-extents="0.1 0.1 0.1"/></body>
    <body name="pin" mass="0.6" rolling-friction="0.002" position="0.7 0.04 -0.4" euler="0 90 0"
          angular-velocity="0 0 180">
      <capsule radius="0.03" half-length="0.2"/>
    </body>
    <body name="wedge" motion="static" position="1.2 0 0.8">
      <hull points="0 0 0  0.4 0 0  0 0 0.3  0.4 0 0.3  0 0.15 0  0 0.15 0.3"/>
    </body>
    <body name="ramp" motion="static" position="-1.4 0 1.2" euler="0 180 0">
      <mesh file="${resources}/meshes/ramp.obj"/>
    </body>
    <!-- Swept left to right and back past the reaching arm, every 4 s. -->
    <body name="bar" motion="kinematic" mass="2">
      <capsule radius="0.025" half-length="0.12"/>
      <path end="loop">
        <key time="0" position="0.35 1.0 0.33" euler="90 0 0"/>
        <key time="2" position="-0.75 1.0 0.33" euler="90 0 0"/>
        <key time="4" position="0.35 1.0 0.33" euler="90 0 0"/>
      </path>
    </body>
  </bodies>

  <tasks>
    <reach character="bcn" hand="right" position="-0.20 1.10 0.50" start="0.3" duration="1.2" hold="3.0"/>
    <reach character="bcn" hand="left" position="0.24 1.12 0.45" start="2.0" duration="1.0" hold="1.5"/>
  </tasks>

  <camera eye="1.6 1.7 2.4" target="-0.1 0.9 0.4" up="0 1 0" fov="50"/>
  <output width="960" height="540" fps="30" duration="6"/>
</scene>
