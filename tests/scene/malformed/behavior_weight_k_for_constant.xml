<!-- expect: 5: <weight> 'k' is for kind 'quadratic' only -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <weight kind="constant" k="0.5"/>
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="pelvis.translation" type="root_translation"/>
      </layout>
    </behavior>
  </character>
</scene>
