<!-- expect: 3: <character> 'fallback' can only be "builtin:default", got 'robot.fbx' -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X" fallback="robot.fbx"/>
</scene>
