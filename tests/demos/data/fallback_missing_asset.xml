<?xml version="1.0" encoding="UTF-8"?>
<!-- An asset that is not there, with a fallback: the built-in character
     runs, and `reach run` warns naming the missing file. -->
<scene version="1" name="fallback_missing_asset">
  <character name="hero" asset="${scene_dir}/not_installed.X" fallback="builtin:default"/>
  <tasks>
    <reach hand="right" position="0.3 1.2 0.4" duration="0.5"/>
  </tasks>
  <output width="96" height="64" fps="30"/>
</scene>
