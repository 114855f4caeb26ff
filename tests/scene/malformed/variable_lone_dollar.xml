<!-- expect: 3: <variable> 'cost': a '$' must start a variable as in ${name}, or be doubled ($$) for a '$' (in '10$') -->
<scene version="1">
  <variable name="cost" value="10$"/>
</scene>
