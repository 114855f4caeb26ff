<!-- expect: 9: joint 'spine_01' is ball: each of its 'values' must be in [-360, 360] degrees, got 1000 -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
      </layout>
      <key swing="0 90">
        <joint name="spine_01" values="0 1000 0"/>
      </key>
    </behavior>
  </character>
</scene>
