<!-- expect: 9: the scene ends with this <reach> (start + duration + hold): the run is 6000.5 s at 30 fps | over 5 characters would record -->
<scene version="1">
  <character name="c0" asset="builtin:default"/>
  <character name="c1" asset="builtin:default"/>
  <character name="c2" asset="builtin:default"/>
  <character name="c3" asset="builtin:default"/>
  <character name="c4" asset="builtin:default"/>
  <tasks>
    <reach character="c0" hand="right" position="0.3 1.2 0.4" start="5999" duration="1"/>
  </tasks>
</scene>
