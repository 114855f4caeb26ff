<!-- expect: 3: <variable> 'name' may use letters, digits and '_', got 'my-dir' -->
<scene version="1">
  <variable name="my-dir" value="x"/>
</scene>
