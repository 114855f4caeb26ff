<!-- expect: 4: <behavior> needs a <layout> of the joints it controls -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <key swing="0 90"/>
    </behavior>
  </character>
</scene>
