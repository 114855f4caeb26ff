<!-- expect: 3: <character> 'asset': file not found: -->
<scene version="1">
  <character name="a" asset="${scene_dir}/nobody.fbx"/>
</scene>
