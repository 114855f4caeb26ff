<?xml version="1.0" encoding="UTF-8"?>
<!-- An <output> name longer than a file name may be (255 bytes on Linux):
     `reach run` fails before the run, saying which. -->
<scene version="1" name="output_name_too_long">
  <character name="hero" asset="builtin:default"/>
  <output width="96" height="64" fps="30" bvh="mmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmmm.bvh"/>
</scene>
