<!-- expect: 6: behavior joint 'spine_07' is neither a joint of character 'a' (builtin:default) nor a role it has -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_07" type="ball"/>
      </layout>
      <key swing="0 90">
        <joint name="spine_07" values="0 3 0"/>
      </key>
    </behavior>
  </character>
</scene>
