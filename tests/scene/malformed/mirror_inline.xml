<!-- expect: 4: <behavior> 'mirror' is for behaviors read from a 'file' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right" mirror="true">
      <layout>
        <joint name="spine_01" type="ball"/>
      </layout>
      <key swing="0 90">
        <joint name="spine_01" values="0 3 0"/>
      </key>
    </behavior>
  </character>
</scene>
