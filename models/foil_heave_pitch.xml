<!-- The heaving and pitching hydrofoil of Table 3.2 and (3.22), Fig. 3.10 and
     3.20. Nondimensional: rho = 1, l = 1, C_L = 1.5, C_D = C_D,linear = 0.5,
     free stream (-3, 0); the chord axis b1 (+x of the site) faces the
     oncoming flow. All three joints are prescribed by the gait servo:
       x = a_x cos(t + phi_x), y = a_y cos(t + phi_y), theta = a_th cos(t + phi_th)
     with a_x = 0, a_y = 1.5, a_th = 30 deg, phi_x = 90, phi_y = 0 deg and here
     phi_th = -45 deg (Fig. 3.20). The servo's path is mean - A cos(W t + psi),
     so psi = phi + 180 deg. Loads in stock MuJoCo. -->
<mujoco model="foil_heave_pitch">
  <compiler angle="radian"/>
  <option timestep="0.005" integrator="RK4" gravity="0 0 0"/>
  <visual>
    <global offwidth="1920" offheight="1080"/>
    <quality offsamples="8"/>
  </visual>
  <custom>
    <text name="finwing:medium" data="density=1 velocity=-3,0,0"/>
    <text name="finwing:foil:foil" data="site=foil_qc chord=1 span=1 cl=1.5 cd=0.5 cd_linear=0.5"/>
    <text name="finwing:gait_servo:gait" data="joints=x,y,theta mapping=joint omega_rad_s=1 amp=0,1.5,0.5235987755982988 phase_deg=270,180,135 mean=0,0,0"/>
  </custom>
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
    <motor name="x" joint="x"/>
    <motor name="y" joint="y"/>
    <motor name="theta" joint="theta"/>
  </actuator>
  <sensor>
    <actuatorfrc name="x_force" actuator="x"/>
    <actuatorfrc name="y_force" actuator="y"/>
    <actuatorfrc name="theta_torque" actuator="theta"/>
  </sensor>
</mujoco>
