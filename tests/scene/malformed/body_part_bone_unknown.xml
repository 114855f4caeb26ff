<!-- expect: 5: body part 'bone': joint 'tail_01' is not in the skeleton of character 'a' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <body-parts>
      <capsule name="tail" bone="tail_01" a="0 0 0" radius="0.05"/>
    </body-parts>
  </character>
</scene>
