<scene version="1" name="pick-and-place">
  <character name="a" asset="builtin:default"/>
  <bodies>
    <body name="floor" motion="static" ground="true" position="0 -0.05 0"><box half-extents="3 0.05 3"/></body>
    <body name="stand" motion="static" position="-0.28 0.90 0.44"><box half-extents="0.07 0.05 0.07"/></body>
    <body name="box" mass="0.4" friction="0.7" position="-0.28 0.99 0.44"><box half-extents="0.04 0.04 0.04"/></body>
    <body name="tray" mass="1" position="0 0.98 0.48"><box half-extents="0.16 0.03 0.08"/></body>
  </bodies>
  <tasks>
    <grasp hand="right" body="box" position="0 0.075 0" euler="0 0 90"/>
    <release hand="left" start="0.02"/>
    <reach hand="left" body="tray" position="0.18 0.03 0" start="0.05" hold="0.1"/>
    <grasp hand="left" body="box" position="0 0.075 0" start="0.1"/>
    <place hand="right" position="-0.55 1.295 0.35" start="0.15" duration="0.1" hold="0"/>
    <release hand="right" start="0.2"/>
  </tasks>
  <output fps="60"/>
</scene>
