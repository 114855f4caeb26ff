<scene version="1" name="inline" angles="degrees">
  <character name="a" asset="builtin:default">
    <behavior arm="right" name="tiny" angles="degrees">
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="clavicle_r" type="ball"/>
      </layout>
      <key swing="0 0"><joint name="spine_01" values="0 0 0"/></key>
      <key swing="0 90"><joint name="spine_01" values="0 10 5"/><joint name="clavicle_r" values="0 8 0"/></key>
      <key swing="60 30" ><joint name="spine_01" values="5 5 0"/></key>
    </behavior>
  </character>
  <tasks>
    <reach character="a" hand="right" position="-0.1 1.2 0.6" start="0" duration="0.4"/>
    <reach character="a" hand="right" position="-0.5 0.6 0.2" start="0.5" duration="0.4"/>
  </tasks>
</scene>
