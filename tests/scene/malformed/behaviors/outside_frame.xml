<behavior name="x" arm="right">
  <layout>
    <joint name="spine_01" type="ball"/>
  </layout>
  <key swing="0 179">
    <joint name="spine_01" values="0 3 0"/>
  </key>
</behavior>
