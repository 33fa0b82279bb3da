<!-- Benchmark: a three-link flag of three foils hinged to the world in a
     free stream (flow towards -x, the links trail behind the pole). Loads in
     stock MuJoCo; finwing's plugins are configured in <custom>. -->
<mujoco model="bench_three_foils">
  <compiler angle="radian"/>
  <option timestep="0.0005" integrator="RK4" gravity="0 0 0"/>
  <custom>
    <text name="finwing:medium" data="density=1000 velocity=-1,0,0 viscosity=1e-6"/>
    <text name="finwing:foil:link1" data="site=link1_qc chord=0.1 span=0.1 cl=1 cd=2 cd_linear=0.1"/>
    <text name="finwing:foil:link2" data="site=link2_qc chord=0.1 span=0.1 cl=1 cd=2 cd_linear=0.1"/>
    <text name="finwing:foil:link3" data="site=link3_qc chord=0.1 span=0.1 cl=1 cd=2 cd_linear=0.1"/>
  </custom>
  <default>
    <joint type="hinge" axis="0 0 1" damping="0.001"/>
    <geom type="box" pos="-0.05 0 0" size="0.05 0.004 0.05" contype="0" conaffinity="0"/>
  </default>
  <worldbody>
    <body name="link1" euler="0 0 0.3">
      <joint name="hinge1"/>
      <inertial pos="-0.05 0 0" mass="0.1" diaginertia="4.2e-5 4.2e-5 8.3e-5"/>
      <geom rgba="0.2 0.4 0.8 1"/>
      <site name="link1_qc" pos="-0.025 0 0"/>
      <body name="link2" pos="-0.1 0 0">
        <joint name="hinge2"/>
        <inertial pos="-0.05 0 0" mass="0.1" diaginertia="4.2e-5 4.2e-5 8.3e-5"/>
        <geom rgba="0.3 0.5 0.8 1"/>
        <site name="link2_qc" pos="-0.025 0 0"/>
        <body name="link3" pos="-0.1 0 0">
          <joint name="hinge3"/>
          <inertial pos="-0.05 0 0" mass="0.1" diaginertia="4.2e-5 4.2e-5 8.3e-5"/>
          <geom rgba="0.4 0.6 0.8 1"/>
          <site name="link3_qc" pos="-0.025 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
