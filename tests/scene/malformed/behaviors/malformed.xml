<behavior name="x" arm="right">
  <layout>
</behavior>
