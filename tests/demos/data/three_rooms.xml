<?xml version="1.0" encoding="UTF-8"?>
<!-- Three meshes, each its own file read: with a tiny load budget the load
     stops before the last, saying how far it got. -->
<scene version="1" name="three_rooms">
  <character name="hero" asset="builtin:default"/>
  <obstacles>
    <mesh name="a" file="${resources}/meshes/environment.obj"/>
    <mesh name="b" file="${resources}/meshes/environment.obj" scale="0.5"/>
    <mesh name="c" file="${resources}/meshes/environment.obj" scale="0.25"/>
  </obstacles>
</scene>
