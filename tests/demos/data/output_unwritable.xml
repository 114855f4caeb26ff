<?xml version="1.0" encoding="UTF-8"?>
<!-- A <output> name whose directory cannot be made: `reach run` fails before
     the run, with the name and why. -->
<scene version="1" name="output_unwritable">
  <character name="hero" asset="builtin:default"/>
  <output width="96" height="64" fps="30" bvh="/dev/null/motion.bvh"/>
</scene>
