<!-- expect: 3: <variable> 'b': unknown variable ${a}; defined: assimp_models, resources, scene_dir -->
<scene version="1">
  <variable name="b" value="${a}/x"/>
</scene>
