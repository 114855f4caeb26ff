<!-- expect: 3: <output> 'frames': frame pattern 'f%d_%d.png': more than one conversion -->
<scene version="1">
  <output frames="f%d_%d.png"/>
</scene>
