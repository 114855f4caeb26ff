<behavior name="bad" arm="right">
  <layout>
    <joint name="spine_01" type="ball"/>
  </layout>
  <key swing="0 90">
    <joint name="spine_01" values="0 x 0"/>
  </key>
</behavior>
