<!-- expect: 3: <physics> 'rate' must be in [10, 10000], got '5' -->
<scene version="1">
  <physics rate="5"/>
</scene>
