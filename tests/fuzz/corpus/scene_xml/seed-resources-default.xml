<?xml version="1.0" encoding="UTF-8"?>
<!--
  The default scene, the one the main job runs: BCN_Epileptic.X (Debian's
  assimp-testmodels, BSD-3-clause; installed by the setup, not committed)
  standing at a table in a furnished room of 13,584 triangles
  (resources/meshes/environment.obj, written by tools/make_environment.cc).
  It reaches over the table, then takes a box from a stand on the table,
  lifts it over the shelf's board and puts it in the shelves on its right,
  where the box settles under gravity; the left hand reaches toward the
  table, and the right hand up. A ball rolls across the far side of the
  table meanwhile. Limbs, roles and collision parts come from the
  rig itself (guessed names, parts fitted to the skinned mesh). Without the
  package the scene falls back to the engine's built-in character.
  docs/scene_format.md describes the format.
-->
<scene version="1" name="default">
  <character name="bcn" asset="${assimp_models}/X/BCN_Epileptic.X" ground="true"
             fallback="builtin:default">
    <placement position="0 0 0.15"/>
    <!-- The pony tail is rigid: leaning back to reach up would press it into
         the upper back, which the body correction would then refuse. -->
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
    <!-- A stand raises the box to where the hand takes it without stooping. -->
    <body name="stand" motion="static" position="-0.28 0.80 0.44">
      <box half-extents="0.07 0.05 0.07"/>
    </body>
    <body name="box" mass="0.4" friction="0.7" position="-0.28 0.89 0.44">
      <box half-extents="0.04 0.04 0.04"/>
    </body>
    <body name="ball" mass="0.15" rolling-friction="0.0005" position="0.55 0.785 0.92"
          velocity="-0.30 0 0">
      <sphere radius="0.035"/>
    </body>
  </bodies>

  <tasks>
    <!-- Over the front of the table. -->
    <reach character="bcn" hand="right" position="-0.20 1.10 0.50" start="0.3" duration="1.2"/>
    <!-- The palm comes down on the box's top and takes it. -->
    <grasp character="bcn" hand="right" body="box" position="0 0.075 0" start="1.8"/>
    <!-- Up over the shelf's board, then in, and let go 3 cm above the board. -->
    <reach character="bcn" hand="right" position="-0.50 1.47 0.25" start="3.0" duration="1.0"/>
    <place character="bcn" hand="right" position="-0.67 1.41 0.22" start="4.1" duration="0.8" hold="1.2"/>
    <!-- The left hand toward the table while the right one waits in the shelf. -->
    <reach character="bcn" hand="left" position="0.24 1.12 0.45" start="4.9" duration="1.0" hold="1.5"/>
    <!-- Up and forward, then back down to the body posture. -->
    <reach character="bcn" hand="right" position="-0.14 1.74 0.42" start="6.0" duration="1.0" hold="1.0"/>
  </tasks>

  <camera eye="1.6 1.7 2.4" target="-0.2 1.1 0.3" up="0 1 0" fov="45"/>
  <output width="960" height="540" fps="30" duration="9"/>
</scene>
