<?xml version="1.0"?>
<scene version="1" name="fuzz-seed">
  <character name="hero" asset="builtin:default">
    <behavior arm="right" file="${resources}/behaviors/normal.xml"/>
  </character>
  <obstacles>
    <box name="table" position="0 0.7 0.6" half-extents="0.5 0.05 0.3"/>
    <sphere name="ball" position="-0.4 1.2 0.4" radius="0.08"/>
    <capsule name="pole" position="0.5 1.0 0.3" radius="0.04" half-length="0.5"/>
  </obstacles>
  <tasks>
    <reach character="hero" hand="right" position="-0.2 1.0 0.5" start="0.1" duration="0.5"/>
    <reach character="hero" hand="left" position="0.3 1.1 0.4" start="0.3" duration="0.4" hold="0.2"/>
    <reach character="hero" hand="right" position="-0.4 1.25 0.4" start="0.8"/>
    <reach character="hero" hand="right" position="-3 1 0" start="1.2" duration="0.3"/>
  </tasks>
</scene>
