<!-- Bad input: well-formed XML that is not an MJCF model. See xml_not_mjcf.xml.expect. -->
<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10">
  <rect width="10" height="10"/>
</svg>
