<!-- expect: 4: <initial-posture> 'frame' must be in [0, 100000000], got '1000000000' -->
<scene version="1">
  <character name="a" asset="${assimp_models}/BVH/01_01.bvh" scale="0.056444">
    <initial-posture from="frame" frame="1000000000"/>
  </character>
</scene>
