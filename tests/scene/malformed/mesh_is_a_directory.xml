<!-- expect: 4: <mesh> 'file': | /resources is a directory, not a file -->
<scene version="1">
  <obstacles>
    <mesh name="m" file="${resources}"/>
  </obstacles>
</scene>
