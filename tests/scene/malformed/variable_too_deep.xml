<!-- expect: 20: <variable> 'd17' is defined through 17 levels of variables; at most 16 -->
<scene version="1">
  <variable name="d0" value="x"/>
  <variable name="d1" value="${d0}/y"/>
  <variable name="d2" value="${d1}/y"/>
  <variable name="d3" value="${d2}/y"/>
  <variable name="d4" value="${d3}/y"/>
  <variable name="d5" value="${d4}/y"/>
  <variable name="d6" value="${d5}/y"/>
  <variable name="d7" value="${d6}/y"/>
  <variable name="d8" value="${d7}/y"/>
  <variable name="d9" value="${d8}/y"/>
  <variable name="d10" value="${d9}/y"/>
  <variable name="d11" value="${d10}/y"/>
  <variable name="d12" value="${d11}/y"/>
  <variable name="d13" value="${d12}/y"/>
  <variable name="d14" value="${d13}/y"/>
  <variable name="d15" value="${d14}/y"/>
  <variable name="d16" value="${d15}/y"/>
  <variable name="d17" value="${d16}/y"/>
  <variable name="d18" value="${d17}/y"/>
  <variable name="d19" value="${d18}/y"/>
</scene>
