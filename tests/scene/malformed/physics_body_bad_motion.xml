<!-- expect: 4: <body> 'motion' must be one of 'static', 'kinematic', 'dynamic', got 'floating' -->
<scene version="1">
  <bodies>
    <body name="b" motion="floating"><sphere radius="0.1"/></body>
  </bodies>
</scene>
