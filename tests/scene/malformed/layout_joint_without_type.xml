<!-- expect: 6: <joint> needs 'type' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01"/>
      </layout>
    </behavior>
  </character>
</scene>
