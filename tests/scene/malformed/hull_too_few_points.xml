<!-- expect: 5: <hull> needs at least 4 points, got 3 -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <body-parts>
      <hull name="h" bone="head" points="0 0 0 1 0 0 0 1 0"/>
    </body-parts>
  </character>
</scene>
