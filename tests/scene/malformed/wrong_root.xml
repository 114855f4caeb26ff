<!-- expect: 2: expected the root element <scene>, got <scen> -->
<scen version="1">
</scen>
