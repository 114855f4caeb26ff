<?xml version="1.0" encoding="UTF-8"?>
<!-- The files <output> names, relative to the working directory, in
     directories that do not exist yet (ReachRun.SceneOutputNamesAreWritten). -->
<scene version="1" name="output_names">
  <character name="hero" asset="builtin:default"/>
  <tasks>
    <reach hand="right" position="-0.2 1.1 0.4" start="0" duration="0.5"/>
  </tasks>
  <output width="96" height="64" fps="30" bvh="named/motion.bvh" csv="named/report.csv"
          gltf="named/deep/motion.glb" frames="named/shots/f_%03d.png"/>
</scene>
