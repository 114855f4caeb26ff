<!-- expect: 3: <character> 'asset': /dev/null is not a regular file (a device, FIFO or socket) -->
<scene version="1">
  <character name="a" asset="/dev/null"/>
</scene>
