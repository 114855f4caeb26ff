<!-- expect: 5: <capsule> 'a': each value must be in [-1000, 1000] m, got '1e9' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <body-parts>
      <capsule name="p" bone="head" a="0 0 1e9" radius="0.1"/>
    </body-parts>
  </character>
</scene>
