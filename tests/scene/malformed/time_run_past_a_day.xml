<!-- expect: 5: the scene ends with this <reach> (start + duration + hold): the run would end at 172801 s | a run lasts at most 86400 s -->
<scene version="1">
  <character name="a" asset="builtin:default"/>
  <tasks>
    <reach hand="right" position="0.3 1.2 0.4" start="86400" duration="1" hold="86400"/>
  </tasks>
</scene>
