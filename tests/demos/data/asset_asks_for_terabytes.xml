<?xml version="1.0" encoding="UTF-8"?>
<!-- A mesh whose header claims 353,535,235,358 vertices (assimp's own
     invalid test model): the load's memory cap makes it fail at once,
     instead of paging the machine for minutes. -->
<scene version="1" name="asset_asks_for_terabytes">
  <character name="hero" asset="builtin:default"/>
  <obstacles>
    <mesh name="claims" file="${assimp_models}/invalid/OutOfMemory.off"/>
  </obstacles>
</scene>
