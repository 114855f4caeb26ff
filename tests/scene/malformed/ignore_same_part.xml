<!-- expect: 5: <ignore> names part 'head' twice; it takes two different parts -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <body-parts>
      <ignore a="head" b="head"/>
    </body-parts>
  </character>
</scene>
