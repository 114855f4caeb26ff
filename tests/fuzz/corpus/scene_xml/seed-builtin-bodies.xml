<scene version="1" name="bodies">
  <character name="a" asset="builtin:default"/>
  <obstacles><box name="table" position="0 0.36 0.6" half-extents="0.4 0.36 0.25"/></obstacles>
  <physics rate="120" max-substeps="4"/>
  <bodies>
    <body name="floor" motion="static" ground="true" position="0 -0.05 0"><box half-extents="3 0.05 3"/></body>
    <body name="cup" mass="0.3" position="0.1 0.9 0.6" euler="0 30 0"><capsule radius="0.04" half-length="0.03"/></body>
    <body name="ball" mass="0.2" position="-0.2 0.8 0.6" velocity="0.5 0 0" angular-velocity="0 0 -360"><sphere radius="0.04"/></body>
    <body name="wedge" position="0.2 1.0 0.5"><hull points="0 0 0 0.1 0 0 0 0 0.1 0.1 0 0.1 0 0.05 0 0 0.05 0.1"/></body>
    <body name="bar" motion="kinematic">
      <box half-extents="0.02 0.02 0.2"/>
      <path end="loop"><key time="0" position="-0.4 1.1 0.35"/><key time="0.5" position="0.4 1.1 0.35"/><key time="1" position="-0.4 1.1 0.35"/></path>
    </body>
  </bodies>
  <tasks><reach hand="right" position="-0.2 1.1 0.4" duration="0.2"/></tasks>
</scene>
