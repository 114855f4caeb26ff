<!-- expect: 2: <scene> needs 'version' (1) -->
<scene name="x">
</scene>
