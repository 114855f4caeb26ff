<!-- expect: 6: <joint> 'type' must be one of 'root_translation', 'ball', 'euler2', 'hinge', got 'spherical' -->
<scene version="1">
  <character name="a" asset="builtin:default">
    <behavior arm="right">
      <layout>
        <joint name="spine_01" type="spherical"/>
      </layout>
    </behavior>
  </character>
</scene>
