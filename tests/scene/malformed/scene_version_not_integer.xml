<!-- expect: 2: <scene> 'version': expected an integer, got '1.0' -->
<scene version="1.0">
</scene>
