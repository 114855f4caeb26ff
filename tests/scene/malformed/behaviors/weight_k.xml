<behavior name="x" arm="right">
  <layout>
    <joint name="spine_01" type="ball"/>
  </layout>
  <weight k="0"/>
  <key swing="0 90">
    <joint name="spine_01" values="0 3 0"/>
  </key>
</behavior>
