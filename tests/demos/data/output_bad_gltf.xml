<?xml version="1.0" encoding="UTF-8"?>
<!-- A <output gltf> name that is neither .gltf nor .glb. -->
<scene version="1" name="output_bad_gltf">
  <character name="hero" asset="builtin:default"/>
  <output width="96" height="64" fps="30" gltf="motion.fbx"/>
</scene>
