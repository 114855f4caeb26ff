<!-- expect: 4: <mesh> 'file': | mesh_is_this_scene.xml: assimp cannot read the file -->
<scene version="1">
  <obstacles>
    <mesh name="m" file="${scene_dir}/mesh_is_this_scene.xml"/>
  </obstacles>
</scene>
