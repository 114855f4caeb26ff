<!-- expect: 4: <body-parts> 'adjacent-hops' must be in [0, 64], got '65' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <body-parts adjacent-hops="65"/>
  </character>
</scene>
