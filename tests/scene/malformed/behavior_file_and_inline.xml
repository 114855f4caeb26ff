<!-- expect: 4: <behavior> with a 'file' takes no inline content -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right" file="${resources}/behaviors/normal.xml">
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="pelvis.translation" type="root_translation"/>
      </layout>
    </behavior>
  </character>
</scene>
