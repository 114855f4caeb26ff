<!-- expect: 10: joint 'spine_01' is ball: 'values' expected 3 numbers, got '1 2' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="pelvis.translation" type="root_translation"/>
      </layout>
      <key swing="0 90">
        <joint name="spine_01" values="1 2"/>
      </key>
    </behavior>
  </character>
</scene>
