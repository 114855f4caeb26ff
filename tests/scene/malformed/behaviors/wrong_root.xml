<scene version="1">
</scene>
