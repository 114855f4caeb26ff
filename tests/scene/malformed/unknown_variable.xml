<!-- expect: 4: unknown variable ${nowhere} -->
<scene version="1">
  <obstacles>
    <mesh name="m" file="${nowhere}/room.obj"/>
  </obstacles>
</scene>
