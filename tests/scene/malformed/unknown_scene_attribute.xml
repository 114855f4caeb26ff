<!-- expect: 2: unknown attribute 'colour' on <scene>; expected one of: version, name, angles -->
<scene version="1" colour="red">
</scene>
