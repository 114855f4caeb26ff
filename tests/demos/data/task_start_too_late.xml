<?xml version="1.0" encoding="UTF-8"?>
<!-- A task starting 1e9 s in: past the range of a scene's times, an error
     at its line (it once overflowed the run's frame count and aborted). -->
<scene version="1" name="task_start_too_late">
  <character name="hero" asset="builtin:default"/>
  <tasks>
    <reach hand="right" position="0.3 1.2 0.4" start="1e9"/>
  </tasks>
</scene>
