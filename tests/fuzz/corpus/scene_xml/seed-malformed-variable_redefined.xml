<!-- expect: 3: variable 'resources' is already defined -->
<scene version="1">
  <variable name="resources" value="/tmp"/>
</scene>
