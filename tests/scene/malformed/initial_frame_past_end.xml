<!-- expect: 4: <initial-posture> 'frame' 99999 is past the last frame (2751) of -->
<scene version="1">
  <character name="a" asset="${assimp_models}/BVH/01_01.bvh" scale="0.056444">
    <initial-posture from="frame" frame="99999"/>
  </character>
</scene>
