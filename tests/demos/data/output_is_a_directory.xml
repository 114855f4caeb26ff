<?xml version="1.0" encoding="UTF-8"?>
<!-- A <output> name that is a directory: the write fails after the run, and
     `reach run` says which file. -->
<scene version="1" name="output_is_a_directory">
  <character name="hero" asset="builtin:default"/>
  <output width="96" height="64" fps="30" csv="."/>
</scene>
