<!-- The fin on a cart of Sec. 3.2.3.5 (Fig. 3.11-3.12). A cart on a rail
     along x ("x") carries a fin whose heave y ("y", slide) and pitch theta
     ("theta", hinge about the quarter-chord point) the gait servo
     prescribes:
       y(t) = y_0 cos(Omega t),  theta(t) = theta_0 cos(Omega t + phi_theta)
     with y_0 = a_y = 1.5 and theta_0 = a_theta = 30 deg of Table 3.2 and
     Omega = 1 rad/s (the frequency of (3.22)); the servo's path is
     mean - A cos(Omega t + psi), so psi = 180 deg and phi_theta + 180 deg,
     here phi_theta = 90 deg (pitch leading heave by a quarter period; see
     docs/averaging.md for the choice). The fin is massless in effect: the
     heave and fin bodies weigh 0.01 kg each with their centres on the pitch
     axis, and the cart 6.98 kg, so the mass along x is m = 7 and the pitch
     does not couple into x. Foil: Table 3.2 coefficients C_L = 1.5, C_D =
     C_D,linear = 0.5; rho = 2, l = 1, unit span (rho l = 2); the free stream
     v_inf = (-0.15, 0) flows towards -x, so the chord axis b1 (+x of the
     site) faces it. -->
<mujoco model="cart_fin">
  <compiler angle="radian"/>
  <option timestep="0.002" integrator="RK4" gravity="0 0 0"/>
  <!-- This model uses finwing's engine plugins (finwing.*), which live in
       finwing's plugin library libfinwing.so. The finwing program loads it
       itself; any other MuJoCo program must load it first: in C with
       mj_loadPluginLibrary, in Python with mujoco.mj_loadPluginLibrary. The
       finwing option plugin-library prints its absolute path. -->
  <extension>
    <plugin plugin="finwing.medium">
      <instance name="medium">
        <config key="density" value="2"/>
        <config key="velocity" value="-0.15,0,0"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.foil">
      <instance name="fin">
        <config key="site" value="fin_qc"/>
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
        <config key="amp" value="1.5,0.5235987755982988"/>
        <config key="phase_deg" value="180,270"/>
        <config key="mean" value="0,0"/>
      </instance>
    </plugin>
  </extension>
  <visual>
    <global offwidth="1280" offheight="720"/>
  </visual>
  <worldbody>
    <light pos="0 0 10" dir="0 0 -1" directional="true"/>
    <body name="cart">
      <joint name="x" type="slide" axis="1 0 0"/>
      <inertial pos="0 0 0" mass="6.98" diaginertia="0.1 0.1 0.1"/>
      <geom type="box" size="0.4 0.2 0.05" pos="0 0 -0.3" contype="0" conaffinity="0" rgba="0.3 0.4 0.8 1"/>
      <body name="heave">
        <joint name="y" type="slide" axis="0 1 0"/>
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-4 1e-4 1e-4"/>
        <body name="fin">
          <joint name="theta" type="hinge" axis="0 0 1"/>
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-4 1e-4 1e-4"/>
          <geom type="box" pos="-0.25 0 0" size="0.5 0.02 0.2" contype="0" conaffinity="0" rgba="0.85 0.55 0.2 1"/>
          <site name="fin_qc" pos="0 0 0" size="0.02"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <plugin name="y" joint="y" plugin="finwing.gait_servo" instance="gait"/>
    <plugin name="theta" joint="theta" plugin="finwing.gait_servo" instance="gait"/>
  </actuator>
</mujoco>
