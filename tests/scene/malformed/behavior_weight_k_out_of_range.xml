<!-- expect: 5: <weight> 'k' must be in (0, 1], got '1.5' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <weight kind="quadratic" k="1.5"/>
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="pelvis.translation" type="root_translation"/>
      </layout>
    </behavior>
  </character>
</scene>
