<!-- expect: 4: variable 'dir' is already defined at line 3 -->
<scene version="1">
  <variable name="dir" value="a"/>
  <variable name="dir" value="b"/>
</scene>
