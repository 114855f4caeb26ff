<!-- expect: 2: <scene> 'version' must be in [1, 1], got '2' -->
<scene version="2">
</scene>
