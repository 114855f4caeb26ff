<!-- expect: 8: <weight> 'constant' must be in [0, 1], got '2' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
      </layout>
      <weight kind="constant" constant="2"/>
      <key swing="0 90">
        <joint name="spine_01" values="0 3 0"/>
      </key>
    </behavior>
  </character>
</scene>
