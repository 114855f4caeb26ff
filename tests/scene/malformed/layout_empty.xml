<!-- expect: 5: <layout> needs at least one <joint> -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
      </layout>
    </behavior>
  </character>
</scene>
