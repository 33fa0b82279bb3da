<!-- The planar two-link mechanism on a cart of Sec. 2.5 (Fig. 2.4), in a
     horizontal plane (gravity along -z does no work on these joints).
       cart: m_c = 1 kg on a rail along x (joint "cart", coordinate x)
       link1, link2: uniform bars of 1 kg/m, l_1 = 0.8 m, l_2 = 1 m,
         I_i = m_i l_i^2 / 12 about their centres; at qpos = 0 both lie along
         +x, so "link1" is theta_1 of the text (the angle of link 1 to the
         rail) and "link2" is theta_2 - theta_1 (MuJoCo hinges are relative
         to the parent; `finwing averaging` with its option absolute-angles
         reports the text's absolute angles).
       joint damping k_d1 = 2 N m s/rad, k_d2 = 1 N m s/rad.
     The control law (2.16), plugin "finwing.vibration" (instance "inputs"):
       F   = -k_pc (x - x_d) - k_dc xdot + omega v_1(omega t)
       tau = tau_s - k_p1 (theta_1 - theta_d1) + omega v_2(omega t)
     with k_pc = 5, k_dc = 2, k_p1 = 10, tau_s = 1 N m and the desired
     configuration x_d = 0, theta_d1 = -pi/9, theta_d2 = pi/9 (link2 =
     2 pi / 9 relative). The input waveforms below are the least-amplitude
     square waves (Theorem 2.6) that satisfy the equilibrium conditions (2.18)
     there, as written by `finwing averaging models/two_link_cart.xml` with
     the options inputs cart,link1 and at cart=0,link1=-20deg,link2=40deg
     (docs/averaging.md); omega = 30 1/s. -->
<mujoco model="two_link_cart">
  <compiler angle="radian"/>
  <option timestep="0.0002" integrator="RK4" gravity="0 0 -9.81"/>
  <!-- This model uses finwing's engine plugins (finwing.*), which live in
       finwing's plugin library libfinwing.so. The finwing program loads it
       itself; any other MuJoCo program must load it first: in C with
       mj_loadPluginLibrary, in Python with mujoco.mj_loadPluginLibrary. The
       finwing option plugin-library prints its absolute path. -->
  <extension>
    <plugin plugin="finwing.vibration">
      <instance name="inputs">
        <config key="kp" value="5,10"/>
        <config key="kd" value="2,0"/>
        <config key="target" value="0,-0.3490658503988659"/>
        <config key="bias" value="0,1"/>
        <config key="omega" value="30"/>
        <config key="shape" value="square"/>
        <config key="v_period" value="6.283185307179586"/>
        <config key="b" value="4.3360796079715387,1.202061873480873"/>
        <config key="phi" value="0,0"/>
      </instance>
    </plugin>
  </extension>
  <worldbody>
    <light pos="0 0 5" dir="0 0 -1" directional="true"/>
    <geom name="rail" type="box" pos="0 0 -0.06" size="3 0.02 0.01" contype="0" conaffinity="0" rgba="0.5 0.5 0.5 1"/>
    <body name="cart">
      <joint name="cart" type="slide" axis="1 0 0"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <geom type="box" size="0.15 0.1 0.04" contype="0" conaffinity="0" rgba="0.3 0.4 0.8 1"/>
      <body name="link1" pos="0 0 0.05">
        <joint name="link1" type="hinge" axis="0 0 1" damping="2"/>
        <inertial pos="0.4 0 0" mass="0.8" diaginertia="1e-6 0.042666666666666665 0.042666666666666665"/>
        <geom type="capsule" fromto="0 0 0 0.8 0 0" size="0.02" contype="0" conaffinity="0" rgba="0.85 0.55 0.2 1"/>
        <body name="link2" pos="0.8 0 0">
          <joint name="link2" type="hinge" axis="0 0 1" damping="1"/>
          <inertial pos="0.5 0 0" mass="1" diaginertia="1e-6 0.08333333333333333 0.08333333333333333"/>
          <geom type="capsule" fromto="0 0 0 1 0 0" size="0.02" contype="0" conaffinity="0" rgba="0.2 0.7 0.4 1"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <plugin name="cart" joint="cart" plugin="finwing.vibration" instance="inputs"/>
    <plugin name="link1" joint="link1" plugin="finwing.vibration" instance="inputs"/>
  </actuator>
</mujoco>
