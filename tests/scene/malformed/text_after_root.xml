<!-- expect: 4: malformed XML (XML_ERROR_PARSING_TEXT) -->
<scene version="1">
</scene>
some words
