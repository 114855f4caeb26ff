<!-- expect: 5: <ignore>: character 'a' has no body part 'B_Tail9' -->
<scene version="1">
  <character name="a" asset="${assimp_models}/X/BCN_Epileptic.X">
    <body-parts fit="mesh">
      <ignore a="B_Spine3" b="B_Tail9"/>
    </body-parts>
  </character>
</scene>
