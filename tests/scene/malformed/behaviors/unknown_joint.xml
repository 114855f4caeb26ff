<behavior name="x" arm="right">
  <layout>
    <joint name="spine_09" type="ball"/>
  </layout>
  <key swing="0 90">
    <joint name="spine_09" values="0 3 0"/>
  </key>
</behavior>
