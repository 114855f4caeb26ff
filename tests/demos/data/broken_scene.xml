<?xml version="1.0" encoding="UTF-8"?>
<!-- A broken scene for the WILL_FAIL demo test: the second reach has no
     position, so `reach run` must refuse it with the line and what to add. -->
<scene version="1" name="broken">
  <character name="hero" asset="builtin:default"/>
  <tasks>
    <reach hand="right" position="-0.2 1.1 0.4" start="0.1" duration="0.5"/>
    <reach hand="right" start="1.0" duration="0.5"/>
  </tasks>
  <output width="96" height="64" fps="30"/>
</scene>
