<!-- expect: 6: <ignore>: the pair 'neck', 'head' is already ignored at line 5 -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <body-parts>
      <ignore a="head" b="neck"/>
      <ignore a="neck" b="head"/>
    </body-parts>
  </character>
</scene>
