<!-- Bad input: a body that moves but has no mass. See mjcf_massless_body.xml.expect. -->
<mujoco model="massless">
  <worldbody>
    <body name="wing">
      <joint name="theta" type="hinge"/>
      <site name="wing_qc"/>
    </body>
  </worldbody>
</mujoco>
