<!-- expect: 6: <reach> 'start' 1 is before the start 2 of this hand's previous task (line 5) -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <tasks>
    <reach hand="right" position="0 1 0.4" start="2"/>
    <reach hand="right" position="0 1 0.4" start="1"/>
  </tasks>
</scene>
