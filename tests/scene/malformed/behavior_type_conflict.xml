<!-- expect: 15: behavior joint 'spine_01' is hinge here but ball in the other arm's behavior -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="pelvis.translation" type="root_translation"/>
      </layout>
      <key swing="0 90">
        <joint name="spine_01" values="0 3 0"/>
      </key>
    </behavior>
    <behavior arm="left">
      <layout>
        <joint name="spine_01" type="hinge"/>
      </layout>
      <key swing="0 90">
        <joint name="spine_01" values="3"/>
      </key>
    </behavior>
  </character>
</scene>
