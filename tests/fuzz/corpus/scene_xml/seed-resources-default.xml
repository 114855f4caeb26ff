<?xml version="1.0" encoding="UTF-8"?>
<!--
  The default scene, the one the main job runs: BCN_Epileptic.X (Debian's
  assimp-testmodels, BSD-3-clause; installed by the setup, not committed)
  standing at a table in a furnished room of 13,584 triangles
  (resources/meshes/environment.obj, written by tools/make_environment.cc),
  reaching over the table, into the shelves on its right, with the left hand
  toward the table, and up. Limbs, roles and collision parts come from the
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

  <tasks>
    <!-- Over the front of the table. -->
    <reach character="bcn" hand="right" position="-0.20 1.10 0.50" start="0.3" duration="1.2"/>
    <!-- Into the shelves on the right, between two boards. -->
    <reach character="bcn" hand="right" position="-0.66 1.38 0.25" start="2.0" duration="1.2"/>
    <!-- The left hand toward the table while the right one is in the shelf. -->
    <reach character="bcn" hand="left" position="0.24 1.12 0.45" start="3.3" duration="1.0" hold="1.5"/>
    <!-- Up and forward, then back down to the body posture. -->
    <reach character="bcn" hand="right" position="-0.14 1.74 0.42" start="4.0" duration="1.0" hold="1.0"/>
  </tasks>

  <camera eye="1.6 1.7 2.4" target="-0.2 1.1 0.3" up="0 1 0" fov="45"/>
  <output width="960" height="540" fps="30" duration="6.5"/>
</scene>
