<!-- expect: 4: <mesh> 'file': /dev/zero is not a regular file (a device, FIFO or socket) -->
<scene version="1">
  <obstacles>
    <mesh name="m" file="/dev/zero"/>
  </obstacles>
</scene>
