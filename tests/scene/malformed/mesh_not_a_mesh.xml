<!-- expect: 4: <mesh> 'file': | default.xml: assimp cannot read the file -->
<scene version="1">
  <obstacles>
    <mesh name="m" file="${resources}/scenes/default.xml"/>
  </obstacles>
</scene>
