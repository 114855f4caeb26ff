<!-- expect: 4: <mesh> 'file': file not found: | /price$list.obj -->
<scene version="1">
  <obstacles>
    <mesh name="m" file="${scene_dir}/price$$list.obj"/>
  </obstacles>
</scene>
