<!-- expect: 3: <output> 'frames': frame pattern 'shot.png': no conversion for the frame number -->
<scene version="1">
  <output frames="shot.png"/>
</scene>
