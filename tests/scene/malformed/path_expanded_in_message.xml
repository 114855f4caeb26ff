<!-- expect: 3: <character> 'asset': file not found: /usr/share/assimp/models/X/missing.X -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/missing.X"/>
</scene>
