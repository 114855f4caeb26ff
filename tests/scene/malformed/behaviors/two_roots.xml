<behavior name="x" arm="right">
  <layout>
    <joint name="spine_01" type="ball"/>
  </layout>
</behavior>
<behavior/>
