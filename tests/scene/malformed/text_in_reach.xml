<!-- expect: 6: unexpected text 'soon' in <reach>; values go in attributes -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <tasks>
    <reach hand="right" position="0 1 0">
      soon
    </reach>
  </tasks>
</scene>
