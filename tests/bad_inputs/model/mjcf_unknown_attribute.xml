<!-- Bad input: an attribute MJCF does not have (finwing keys go in <config> elements of <extension>, not in attributes). See mjcf_unknown_attribute.xml.expect. -->
<mujoco model="attribute">
  <worldbody>
    <body name="wing">
      <joint type="hinge"/>
      <geom type="box" size="0.05 0.005 0.05" chord="0.1"/>
    </body>
  </worldbody>
</mujoco>
