<!-- expect: 4: <body-parts> 'rest-clearance' must be in [0, 1000] m, got '-1' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <body-parts rest-clearance="-1"/>
  </character>
</scene>
