<!-- expect: 4: a second root element <tasks> after the <scene> of line 2 -->
<scene version="1">
</scene>
<tasks>
</tasks>
