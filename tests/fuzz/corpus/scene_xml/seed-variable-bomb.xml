<scene version="1">
  <variable name="v0" value="xy"/>
  <variable name="v1" value="${v0}${v0}$$"/>
  <variable name="v2" value="${v1}${v1}$$"/>
  <variable name="v3" value="${v2}${v2}$$"/>
  <variable name="v4" value="${v3}${v3}$$"/>
  <variable name="v5" value="${v4}${v4}$$"/>
  <variable name="v6" value="${v5}${v5}$$"/>
  <variable name="v7" value="${v6}${v6}$$"/>
  <variable name="v8" value="${v7}${v7}$$"/>
  <variable name="v9" value="${v8}${v8}$$"/>
  <variable name="v10" value="${v9}${v9}$$"/>
  <variable name="v11" value="${v10}${v10}$$"/>
  <variable name="v12" value="${v11}${v11}$$"/>
  <variable name="v13" value="${v12}${v12}$$"/>
  <variable name="v14" value="${v13}${v13}$$"/>
  <variable name="v15" value="${v14}${v14}$$"/>
</scene>
