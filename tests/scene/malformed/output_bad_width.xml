<!-- expect: 3: <output> 'width' must be in [1, 8192], got '-5' -->
<scene version="1">
  <output width="-5"/>
</scene>
