<!-- expect: 4: <ignore> needs 'b' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <body-parts><ignore a="spine_03"/></body-parts>
  </character>
</scene>
