<!-- expect: 6: a body part named 'palm' is already at line 5 -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <body-parts>
      <capsule name="palm" bone="hand_r" a="0 0 0" radius="0.03"/>
      <capsule name="palm" bone="hand_l" a="0 0 0" radius="0.03"/>
    </body-parts>
  </character>
</scene>
