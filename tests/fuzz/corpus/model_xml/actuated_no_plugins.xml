<mujoco>
  <size nconmax="4"/>
  <worldbody><geom type="plane" size="1 1 0.1"/>
    <body name="arm" pos="0 0 0.2"><joint name="shoulder" type="hinge" range="-1 1" limited="true"/>
      <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.02"/></body>
  </worldbody>
  <actuator><position name="servo" joint="shoulder" kp="10" ctrlrange="-1 1" ctrllimited="true"/></actuator>
</mujoco>
