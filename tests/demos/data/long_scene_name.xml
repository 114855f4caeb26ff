<?xml version="1.0" encoding="UTF-8"?>
<!-- A scene name of 250 bytes: the output directory's files named after it
     (<name>_sheet.png: 260 bytes) are too long, and `reach run` says so
     before the run. -->
<scene version="1" name="ssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssssss">
  <character name="hero" asset="builtin:default"/>
  <output width="96" height="64" fps="30"/>
</scene>
