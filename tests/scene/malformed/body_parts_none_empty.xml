<!-- expect: 4: <body-parts fit="none"> needs at least one <capsule> or <hull> -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <body-parts fit="none"/>
  </character>
</scene>
