<!-- The heaving and pitching hydrofoil of Table 3.2 and (3.22), Fig. 3.10 and
     3.20. Nondimensional: rho = 1, l = 1, C_L = 1.5, C_D = C_D,linear = 0.5,
     free stream (-3, 0); the chord axis b1 (+x of the site) faces the
     oncoming flow. All three joints are prescribed by the gait servo:
       x = a_x cos(t + phi_x), y = a_y cos(t + phi_y), theta = a_th cos(t + phi_th)
     with a_x = 0, a_y = 1.5, a_th = 30 deg, phi_x = 90, phi_y = 0 deg and here
     phi_th = -45 deg (Fig. 3.20). The servo's path is mean - A cos(W t + psi),
     so psi = phi + 180 deg. -->
<mujoco model="foil_heave_pitch">
  <compiler angle="radian"/>
  <option timestep="0.005" integrator="RK4" gravity="0 0 0"/>
  <!-- This model uses finwing's engine plugins (finwing.*), which live in
       finwing's plugin library libfinwing.so. The finwing program loads it
       itself; any other MuJoCo program must load it first: in C with
       mj_loadPluginLibrary, in Python with mujoco.mj_loadPluginLibrary. The
       finwing option plugin-library prints its absolute path. -->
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
        <config key="span" value="1"/>
        <config key="cl" value="1.5"/>
        <config key="cd" value="0.5"/>
        <config key="cd_linear" value="0.5"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.gait_servo">
      <instance name="gait">
        <config key="mapping" value="joint"/>
        <config key="omega_rad_s" value="1"/>
        <config key="amp" value="0,1.5,0.5235987755982988"/>
        <config key="phase_deg" value="270,180,135"/>
        <config key="mean" value="0,0,0"/>
      </instance>
    </plugin>
  </extension>
  <visual>
    <global offwidth="1920" offheight="1080"/>
    <quality offsamples="8"/>
  </visual>
  <worldbody>
    <light pos="0 0 10" dir="0 0 -1" directional="true"/>
    <body name="foil">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 1 0"/>
      <joint name="theta" type="hinge" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.05 0.05 0.1"/>
      <geom type="box" pos="-0.25 0 0" size="0.5 0.03 0.2" contype="0" conaffinity="0" rgba="0.85 0.55 0.2 1"/>
      <site name="foil_qc" pos="0 0 0" size="0.02"/>
    </body>
  </worldbody>
  <actuator>
    <plugin name="x" joint="x" plugin="finwing.gait_servo" instance="gait"/>
    <plugin name="y" joint="y" plugin="finwing.gait_servo" instance="gait"/>
    <plugin name="theta" joint="theta" plugin="finwing.gait_servo" instance="gait"/>
  </actuator>
  <sensor>
    <actuatorfrc name="x_force" actuator="x"/>
    <actuatorfrc name="y_force" actuator="y"/>
    <actuatorfrc name="theta_torque" actuator="theta"/>
  </sensor>
</mujoco>
