<!-- expect: 5: <capsule> 'radius' must be in (0, 1000] m, got '5000' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <body-parts>
      <capsule name="p" bone="head" a="0 0 0" radius="5000"/>
    </body-parts>
  </character>
</scene>
