<!-- expect: 3: malformed XML (XML_ERROR_MISMATCHED_ELEMENT) -->
<scene version="1">
  <character name="a" asset="builtin:default">
</scene>
