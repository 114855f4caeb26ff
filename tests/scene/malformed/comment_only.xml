<!-- expect: 1: the file has no element (only comments or declarations); expected a <scene> element -->
<!-- nothing here -->
<!-- nor here -->
