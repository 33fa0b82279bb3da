<!-- Bad input: an element is not closed. See xml_malformed.xml.expect. -->
<mujoco model="unclosed">
  <worldbody>
    <body name="wing">
      <geom type="box" size="0.05 0.005 0.05"/>
  </worldbody>
</mujoco>
