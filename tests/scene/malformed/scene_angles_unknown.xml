<!-- expect: 2: <scene> 'angles' must be one of 'degrees', 'radians', got 'gradians' -->
<scene version="1" angles="gradians">
</scene>
