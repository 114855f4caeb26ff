<!-- expect: 3: <variable> 'u': unterminated ${ in '${resources/x' -->
<scene version="1">
  <variable name="u" value="${resources/x"/>
</scene>
