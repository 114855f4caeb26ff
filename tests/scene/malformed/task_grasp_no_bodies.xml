<!-- expect: 5: <grasp> 'body': no body named 'box'; the scene's <bodies> (given before <tasks>) has none -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <tasks>
    <grasp hand="right" body="box" position="0 0.06 0"/>
  </tasks>
</scene>
