<!-- expect: 5: body part 'head': character 'a' already has a part of that name, fitted to its bone -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <body-parts>
      <capsule name="head" bone="head" a="0 0.1 0" radius="0.05"/>
    </body-parts>
  </character>
</scene>
