<!-- expect: 8: <key> needs 'swing' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="ball"/>
      </layout>
      <key>
        <joint name="spine_01" values="0 3 0"/>
      </key>
    </behavior>
  </character>
</scene>
