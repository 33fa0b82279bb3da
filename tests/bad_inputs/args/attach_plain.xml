<mujoco model="plain">
  <worldbody>
    <body name="head">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="yaw" type="hinge" axis="0 0 1"/>
      <geom type="capsule" fromto="0 0 0 -0.5 0 0" size="0.05"/>
    </body>
  </worldbody>
</mujoco>
