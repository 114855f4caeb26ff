<!-- expect: 8: <search> needs min <= max, got min 100, max 10 -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
      </layout>
      <search min="100" max="10"/>
      <key swing="0 90">
        <joint name="spine_01" values="0 3 0"/>
      </key>
    </behavior>
  </character>
</scene>
