<?xml version="1.0" encoding="UTF-8"?>
<!--
  A complete, commented scene: every element and attribute of the format,
  each with its meaning, unit and default. docs/scene_format.md is the
  reference; tests/scene load this file, save it and load it again.

  Units: lengths in metres, times in seconds, angles in the scene's unit
  (degrees unless angles="radians"). The world is y up.

  Paths may use ${variables}: ${resources} (this repository's resources/),
  ${assimp_models} (the Debian assimp-testmodels package), ${scene_dir} (this
  file's directory) and any <variable> defined above their use. A relative
  path is relative to this file's directory. A missing file is an error at
  its line.
-->
<scene version="1" name="example" angles="degrees">

  <!-- A variable: a name (letters, digits, _) and a value, which may use the
       variables defined before it. -->
  <variable name="behaviors" value="${resources}/behaviors"/>

  <!--
    A character. name: unique in the scene. asset: a skinned or skeleton-only
    file assimp reads (glTF/GLB, FBX, Collada, .X, BVH, ...), or
    "builtin:default" for the engine's built-in 1.75 m humanoid.
      scale    asset units to metres (> 0, default 1; CMU BVH: 0.056444)
      up       the asset's up axis, y (default) or z (turned to y)
      forward  the character's forward in model space once y is up
               (perpendicular to y, default 0 0 1)
      ground   true: move the model so its lowest vertex is at y = 0
      fallback "builtin:default": used instead when the asset file is
               missing (for scenes that rely on guessed limbs and roles;
               resources/scenes/default.xml uses it)
      guess-limbs   false: every limb must be given with <limb>
      right-weight  two-arm merge handedness in [0, 1] (0.5: ambidextrous)
    This asset is BCN_Epileptic.X from the assimp-testmodels package
    (BSD-3-clause, /usr/share/doc/assimp-testmodels/copyright): 54 bones,
    about 5k triangles, arms down; it is not copied into this repository.
  -->
  <character name="hero" asset="${assimp_models}/X/BCN_Epileptic.X"
             scale="1" up="y" forward="0 0 1" ground="true"
             guess-limbs="true" right-weight="0.5">

    <!-- Where the model stands in the world: position (m) and a rotation,
         euler="rx ry rz" (R = Rz Ry Rx, x applied first) or
         quaternion="w x y z" (unit). Default: the origin, unturned. -->
    <placement position="0 0 0" euler="0 0 0"/>

    <!-- The limbs by joint name (kind: right-arm, left-arm, right-leg,
         left-leg). Limbs not given are guessed from the joint names
         (Mixamo, CMU BVH, Biped, Left/Right and .L/_l conventions).
         end-offset: the effector (palm centre, sole) in the end joint's
         frame, m (default 0 0 0). <limits> replace the limb's defaults:
         base-swing and end-swing "rx ry" (ellipse semi-axes of eq. 7),
         base-twist, mid-flexion and mid-twist "min max". -->
    <limb kind="right-arm" base="B_UpperArm_Right" mid="B_ForeArm_Right" end="B_Hand_Right"
          end-offset="0.045 0 0">
      <limits base-swing="100 110" base-twist="-90 110" mid-flexion="0 150"
              mid-twist="-90 90" end-swing="75 30"/>
    </limb>

    <!-- A role (the default character's joint names, which behaviors use:
         pelvis, spine_01..03, neck, head, clavicle_r/l, upperarm_r, ...) given
         a joint of this rig, replacing the guess. -->
    <alias role="spine_02" joint="B_Spine3"/>

    <!-- Collision body parts. fit: "skeleton" (capsules along the bones),
         "mesh" (fitted to the skinned mesh; hulls="true" for convex hulls),
         "none" (only the listed parts), "default" (the built-in character's
         hand-fitted capsules; for assets it means skeleton).
         adjacent-hops and rest-clearance (m) filter the self-collision
         pairs (engine collision_world.h). Listed parts are added: a capsule
         from a to b (bone frame, m; b defaults to a: a sphere) with a radius,
         or the convex hull of points (x y z ..., at least 4). -->
    <body-parts fit="mesh" hulls="false" adjacent-hops="1" rest-clearance="0">
      <capsule name="right_palm" bone="B_Hand_Right" a="0.02 0 0" b="0.07 0 0" radius="0.03"/>
      <hull name="left_palm" bone="hand_l"
            points="0.02 -0.02 -0.03  0.08 -0.02 -0.03  0.02 0.02 -0.03  0.02 -0.02 0.03"/>
    </body-parts>

    <!-- p_init, the posture the behaviors blend from. from: "default" (the
         asset's rest pose, relaxed), "rest" (the asset's bind pose) or
         "frame" (frame N, 0-based, of the asset's animation, e.g. a BVH
         motion). relax: "auto" (the default with from="default": the arms
         down at the sides, and legs that stand apart under the hips),
         "always" (the legs too) or "never" (the default with rest and
         frame); limbs given by <limb> stay as given. Then <limb>
         sets a limb's configuration v0..v6 (limb.h: base swing, base twist,
         mid flexion, mid twist, end swing) and <joint> a joint's value by
         type: root_translation (m, body frame, from the rest position),
         ball "swing-x swing-y twist", euler2 "flexion twist", hinge
         "angle" (the type defaults to root_translation for "<joint>.translation",
         else ball). Here the legs are slightly apart, the feet kept level
         and the pelvis lowered so they stay on the floor. -->
    <initial-posture from="default">
      <limb kind="right-leg" config="6 0 0 0 0 -6 0"/>
      <limb kind="left-leg" config="-6 0 0 0 0 6 0"/>
      <joint name="pelvis.translation" type="root_translation" values="0 -0.0048 0"/>
    </initial-posture>

    <!-- The behavior of each arm (arm: right or left), from a file
         (resources/behaviors/*.xml), or inline. mirror="true" uses the
         mirror image of a behavior made for the other arm. -->
    <behavior arm="right" file="${behaviors}/normal.xml"/>

    <!-- An inline behavior: the same elements as a behavior file's root
         (docs/scene_format.md, "Behaviors"), its angles in the scene's unit
         unless it says otherwise. -->
    <behavior arm="left" name="small">
      <!-- The valid swing ellipse (eq. 7) and the frame margin around it;
           default: the shoulder's limits and 20 degrees. -->
      <range base-swing="100 110" frame-margin="20"/>
      <!-- f_weight: quadratic (the paper's, k in (0, 1]), smoothstep or
           constant (u in [0, 1]); arm-length: a in m (default: the arm in
           full extension). Both arms of a character share one f_weight. -->
      <weight kind="quadratic" k="0.8"/>
      <!-- The default swivel search (paper "Automatic Swivel Angle
           Determination"): initial, min, max, step, growth in the angle
           unit; max-tests; limit-intervals. Defaults: the arm's. -->
      <search initial="30" min="-15" max="130" step="2" growth="0" max-tests="80"
              limit-intervals="true"/>
      <!-- The joints the behavior controls and their types. -->
      <layout>
        <joint name="pelvis.translation" type="root_translation"/>
        <joint name="spine_03" type="ball"/>
        <joint name="clavicle_l" type="ball"/>
      </layout>
      <!-- The neutral posture (the frame keys' and invalid queries'); joints
           not listed are 0. -->
      <neutral>
        <joint name="spine_03" values="0 0 0"/>
      </neutral>
      <!-- A frame key's posture (corner 0..3: (-,-) (+,-) (+,+) (-,+)): the
           neutral with these joints replaced, and its own swivel search. -->
      <frame-key corner="2">
        <joint name="spine_03" values="0 3 0"/>
        <swivel initial="30" min="-15" max="130"/>
      </frame-key>
      <!-- Key postures at shoulder swings (sx, sy). A key sets only the
           joints it lists (the paper's masks); <swivel> gives it its own
           swivel initial, min and max (paper "Extended Behaviors"). -->
      <key swing="0 90">
        <joint name="pelvis.translation" values="0 -0.01 -0.02"/>
        <joint name="spine_03" values="0 3 -4"/>
        <joint name="clavicle_l" values="0 8 0"/>
        <swivel initial="40" min="-15" max="130"/>
      </key>
      <key swing="-60 30">
        <joint name="clavicle_l" values="15 0 0"/>
      </key>
    </behavior>
  </character>

  <!-- Obstacles, each with a name (unique). box: position, rotation (euler or
       quaternion) and half-extents; sphere: position and radius; capsule:
       position, rotation and a radius around a segment of +-half-length
       along its z; mesh: a triangle file (OBJ, STL, PLY, glTF, ...) with
       position, rotation, scale, up (y or z) and closed ("true": the
       triangles bound solids, so a part inside counts as a contact). -->
  <obstacles>
    <box name="crate" position="0.3 0.2 0.5" euler="0 30 0" half-extents="0.2 0.2 0.2"/>
    <sphere name="ball" position="-0.4 1.2 0.6" radius="0.08"/>
    <capsule name="bar" position="0 2.1 0.4" quaternion="0.70710678118654757 0 0.70710678118654757 0"
             radius="0.02" half-length="0.5"/>
    <mesh name="room" file="${resources}/meshes/environment.obj" position="0 0 0"
          scale="1" up="y" closed="true"/>
  </obstacles>

  <!-- The physics world (engine physics_world.h): the scene has one when it
       gives <physics> or <bodies>. gravity (m/s^2, default 0 -9.81 0); rate:
       fixed steps per second (10..10000, default 240); max-substeps per frame
       (1..1000, default 16: time beyond them is dropped, not owed);
       solver-iterations (1..1000, default 10); sleeping (default true: bodies
       at rest sleep until something touches them); friction (>= 0, default
       0.5) and restitution ([0, 1], default 0) of the obstacles and of the
       characters' parts. -->
  <physics gravity="0 -9.81 0" rate="240" max-substeps="16" solver-iterations="10"
           sleeping="true" friction="0.6" restitution="0"/>

  <!-- Bodies of the physics world, each with a name (unique among bodies) and
       one shape: <box half-extents>, <sphere radius>, <capsule radius
       half-length> (segment along its z), <hull points> (x y z ..., at least
       4, with volume) or <mesh file scale up> (static only). motion: dynamic
       (default: moved by the simulation), kinematic (moved along its <path>,
       or by the game) or static. mass (kg; dynamic > 0, default 1; kinematic
       >= 0: what it weighs once made dynamic; static: none). friction (>= 0,
       0.5), restitution ([0, 1], 0), rolling-friction (m, >= 0, 0),
       linear-damping and angular-damping ([0, 1] per second, 0). position and
       euler or quaternion: where it starts. velocity (m/s) and
       angular-velocity (angle unit per s): a dynamic body's start. ground
       (static bodies): the characters stand on it, so their feet, which the
       leg IK plants, are not tested against it. Every body is an obstacle of
       the collision world too, where it is each frame: the arm's search and
       the body's correction avoid it; the characters' parts push it. -->
  <bodies>
    <body name="floor" motion="static" ground="true" position="0 -0.05 0.7">
      <box half-extents="2.5 0.05 2.7"/>
    </body>
    <body name="book" motion="dynamic" mass="0.8" friction="0.5" restitution="0.05"
          position="0.42 1.1 0.92" euler="10 25 -5">
      <box half-extents="0.09 0.02 0.12"/>
    </body>
    <body name="orange" mass="0.2" rolling-friction="0.001" linear-damping="0.05"
          angular-damping="0.05" position="-0.45 0.79 0.95" velocity="0.5 0 0"
          angular-velocity="0 0 -720">
      <sphere radius="0.04"/>
    </body>
    <body name="wedge" motion="static" position="1.2 0 0.8">
      <hull points="0 0 0  0.4 0 0  0 0 0.3  0.4 0 0.3  0 0.15 0  0 0.15 0.3"/>
    </body>
    <body name="ramp" motion="static" position="-1.4 0 1.2" euler="0 180 0">
      <mesh file="${resources}/meshes/ramp.obj" scale="1" up="y"/>
    </body>
    <!-- A kinematic body on a path: timed keys (s since the scene's start,
         increasing), positions linear and rotations slerped between them;
         end: hold (default: stays at the last key) or loop (starts over). -->
    <body name="bar" motion="kinematic" mass="2">
      <capsule radius="0.025" half-length="0.12"/>
      <path end="loop">
        <key time="0" position="0.35 1.0 0.33" euler="90 0 0"/>
        <key time="2" position="-0.75 1.0 0.33" euler="90 0 0"/>
        <key time="4" position="0.35 1.0 0.33" euler="90 0 0"/>
      </path>
    </body>
  </bodies>

  <!-- Tasks: a timeline of reach targets per hand. character (needed when
       the scene has several), hand (right or left), position (m) and an
       optional orientation of the hand (euler or quaternion; without one
       only the position is reached) in space "world" (default) or
       "character" (the placement's frame). start (s, default 0): when the
       hand sets off from wherever it is; duration (s): the motion's time
       (default: Fitts' law from the distance); hold (s): how long the hand
       stays once there before it returns to the body posture (default:
       until its next task). A hand's tasks go in time order; a later one
       retargets a moving hand smoothly. -->
  <tasks>
    <reach character="hero" hand="right" position="-0.25 0.95 0.45" start="0.2" duration="1.2"/>
    <reach character="hero" hand="right" position="-0.70 1.30 0.20" euler="0 -90 0" start="1.8"
           duration="1.0" hold="0.8"/>
    <reach character="hero" hand="left" space="character" position="0.25 1.0 0.4" start="0.5"
           hold="1.0"/>
  </tasks>

  <!-- The demos' camera: eye, target, up, vertical fov (angle unit). -->
  <camera eye="1.8 1.6 2.6" target="0 1.0 0.3" up="0 1 0" fov="45"/>

  <!-- What the demos write: image size (pixels), frames per second, duration
       (s; default: until the last task ends), and files (relative to the
       working directory; absent: not written, empty: an error): bvh (the motion),
       csv (the per-frame report), gltf (the skinned character and its
       motion, .gltf or .glb), frames (a printf pattern for the images `reach run` keeps:
       every Nth with its option frames N). reach run writes these besides
       its own output directory (out/example/ by default, which has a BVH,
       CSV, .glb and frames of its own): run from the repository root, they
       land in out/example/named/. -->
  <output width="960" height="540" fps="30" duration="4"
          bvh="out/example/named/example.bvh" csv="out/example/named/example.csv"
          gltf="out/example/named/example.gltf" frames="out/example/named/example_%04d.png"/>
</scene>
