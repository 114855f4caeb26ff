<!-- expect: 10: <swivel> 'initial' must be in [-360, 360] degrees, got '1000' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
      </layout>
      <key swing="0 90">
        <joint name="spine_01" values="0 3 0"/>
        <swivel initial="1000" min="-15" max="130"/>
      </key>
    </behavior>
  </character>
</scene>
