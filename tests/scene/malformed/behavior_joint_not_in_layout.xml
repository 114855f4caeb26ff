<!-- expect: 10: joint 'spine_02' is not in the behavior's <layout>; expected one of: pelvis.translation, spine_01 -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="pelvis.translation" type="root_translation"/>
      </layout>
      <key swing="0 90">
        <joint name="spine_02" values="0 0 0"/>
      </key>
    </behavior>
  </character>
</scene>
