<!-- expect: 8: <weight> 'arm-length' must be in (0, 1000] m, got '1e9' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
      </layout>
      <weight arm-length="1e9"/>
      <key swing="0 90">
        <joint name="spine_01" values="0 3 0"/>
      </key>
    </behavior>
  </character>
</scene>
