<mujoco model="cart_link">
  <option timestep="0.001" integrator="RK4"/>
  <extension>
    <plugin plugin="finwing.vibration">
      <instance name="inputs">
        <config key="kp" value="5,10"/>
        <config key="kd" value="2,0"/>
        <config key="omega" value="30"/>
        <config key="shape" value="square"/>
        <config key="b" value="4,1.2"/>
      </instance>
    </plugin>
  </extension>
  <worldbody>
    <body name="cart">
      <joint name="cart" type="slide" axis="1 0 0"/>
      <geom size="0.1" mass="1"/>
      <body name="link">
        <joint name="link" type="hinge" axis="0 0 1" damping="1"/>
        <geom type="capsule" fromto="0 0 0 1 0 0" size="0.02" mass="1"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <plugin joint="cart" plugin="finwing.vibration" instance="inputs"/>
    <plugin joint="link" plugin="finwing.vibration" instance="inputs"/>
  </actuator>
</mujoco>
