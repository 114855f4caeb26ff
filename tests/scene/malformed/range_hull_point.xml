<!-- expect: 5: <hull> 'points': each value must be in [-1000, 1000] m, got '-1e9' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <body-parts>
      <hull name="h" bone="head" points="0 0 0  1 0 0  0 1 0  0 0 -1e9"/>
    </body-parts>
  </character>
</scene>
