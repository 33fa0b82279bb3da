<!-- Benchmark: a three-link flag of three foils hinged to the world in a
     free stream (flow towards -x, the links trail behind the pole);
     finwing's plugins are configured in <extension>. -->
<mujoco model="bench_three_foils">
  <compiler angle="radian"/>
  <option timestep="0.0005" integrator="RK4" gravity="0 0 0"/>
  <!-- This model uses finwing's engine plugins (finwing.*), which live in
       finwing's plugin library libfinwing.so. The finwing program loads it
       itself; any other MuJoCo program must load it first: in C with
       mj_loadPluginLibrary, in Python with mujoco.mj_loadPluginLibrary. The
       finwing option plugin-library prints its absolute path. -->
  <extension>
    <plugin plugin="finwing.medium">
      <instance name="medium">
        <config key="density" value="1000"/>
        <config key="velocity" value="-1,0,0"/>
        <config key="viscosity" value="1e-6"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.foil">
      <instance name="link1">
        <config key="site" value="link1_qc"/>
        <config key="chord" value="0.1"/>
        <config key="span" value="0.1"/>
        <config key="cl" value="1"/>
        <config key="cd" value="2"/>
        <config key="cd_linear" value="0.1"/>
      </instance>
      <instance name="link2">
        <config key="site" value="link2_qc"/>
        <config key="chord" value="0.1"/>
        <config key="span" value="0.1"/>
        <config key="cl" value="1"/>
        <config key="cd" value="2"/>
        <config key="cd_linear" value="0.1"/>
      </instance>
      <instance name="link3">
        <config key="site" value="link3_qc"/>
        <config key="chord" value="0.1"/>
        <config key="span" value="0.1"/>
        <config key="cl" value="1"/>
        <config key="cd" value="2"/>
        <config key="cd_linear" value="0.1"/>
      </instance>
    </plugin>
  </extension>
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
