<!-- expect: 4: unknown element <skin> in <character> -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <skin/>
  </character>
</scene>
