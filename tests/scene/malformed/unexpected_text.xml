<!-- expect: 4: unexpected text 'hello' in <obstacles>; values go in attributes -->
<scene version="1">
  <obstacles>
    hello
  </obstacles>
</scene>
