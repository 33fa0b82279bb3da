<mujoco model="heave_pitch">
  <option timestep="0.005" integrator="RK4" gravity="0 0 0"/>
  <extension>
    <plugin plugin="finwing.medium">
      <instance name="medium">
        <config key="density" value="1"/>
        <config key="velocity" value="-3,0,0"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.foil">
      <instance name="foil">
        <config key="site" value="foil_qc"/>
        <config key="chord" value="1"/>
        <config key="cl" value="1.5"/>
        <config key="cd" value="0.5"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.gait_servo">
      <instance name="gait">
        <config key="mapping" value="joint"/>
        <config key="omega_rad_s" value="1"/>
        <config key="amp" value="1.5,0.5"/>
        <config key="phase_deg" value="180,135"/>
      </instance>
    </plugin>
  </extension>
  <worldbody>
    <body name="foil">
      <joint name="y" type="slide" axis="0 1 0"/>
      <joint name="theta" type="hinge" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.05 0.05 0.1"/>
      <site name="foil_qc" pos="0 0 0"/>
    </body>
  </worldbody>
  <actuator>
    <plugin name="y" joint="y" plugin="finwing.gait_servo" instance="gait"/>
    <plugin name="theta" joint="theta" gear="2" plugin="finwing.gait_servo" instance="gait"/>
  </actuator>
  <sensor>
    <actuatorfrc name="y_force" actuator="y"/>
  </sensor>
</mujoco>
