<behavior name="tiny" arm="left" angles="radians">
  <weight kind="smoothstep"/>
  <search initial="0.5" min="-0.2" max="2.0" step="0.05" max-tests="40"/>
  <layout>
    <joint name="pelvis.translation" type="root_translation"/>
    <joint name="spine_02" type="ball"/>
  </layout>
  <key swing="0 0"><joint name="spine_02" values="0 0 0"/></key>
  <key swing="0 1.5"><joint name="pelvis.translation" values="0 -0.05 0"/><joint name="spine_02" values="0 0.1 0.2"/>
    <swivel initial="0.8" min="0.1" max="1.2"/>
  </key>
  <key swing="-1.0 0.2"><joint name="spine_02" values="-0.1 0 0"/></key>
</behavior>
