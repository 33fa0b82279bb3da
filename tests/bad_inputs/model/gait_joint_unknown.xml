<!-- Bad input: an actuator of the gait servo names a joint the model does not have. See gait_joint_unknown.xml.expect. -->
<mujoco model="tuna">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="RK4" gravity="0 0 0" density="0" viscosity="0"/>
  <!-- This model uses finwing's engine plugins (finwing.*), which live in
       finwing's plugin library libfinwing.so. The finwing program loads it
       itself; any other MuJoCo program must load it first: in C with
       mj_loadPluginLibrary, in Python with mujoco.mj_loadPluginLibrary. The
       finwing option plugin-library prints its absolute path. -->
  <extension>
    <plugin plugin="finwing.medium">
      <instance name="medium">
        <config key="density" value="1000"/>
        <config key="velocity" value="0,0,0"/>
        <config key="viscosity" value="1e-06"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.foil">
      <instance name="body">
        <config key="site" value="body_qc"/>
        <config key="chord" value="0.8"/>
        <config key="span" value="1"/>
        <config key="cl" value="1"/>
        <config key="cd" value="2"/>
        <config key="cd_linear" value="2"/>
      </instance>
      <instance name="fin1">
        <config key="site" value="fin1_qc"/>
        <config key="chord" value="0.1"/>
        <config key="span" value="1"/>
        <config key="cl" value="6"/>
        <config key="cd" value="2"/>
        <config key="cd_linear" value="2"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.downwash">
      <instance name="downwash">
        <config key="foils" value="body,fin1"/>
        <config key="c_gamma" value="1,1"/>
        <config key="vortex_span" value="inf,inf"/>
        <config key="form" value="kutta"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.added_mass">
      <instance name="added_mass">
        <config key="foils" value="body,fin1"/>
        <config key="form" value="ellipse"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.gait_servo">
      <instance name="gait">
        <config key="mapping" value="body_relative"/>
        <config key="omega_hz" value="15"/>
        <config key="amp_deg" value="30"/>
      </instance>
    </plugin>
  </extension>
  <visual>
    <global offwidth="1920" offheight="1080"/>
    <quality offsamples="8"/>
  </visual>
  <custom>
    <text name="finwing:morphology" data="links=1 l0=1 beta_b=0.8 beta=0.2 beta_f=0.5 mass_body=5 mass_peduncle=0.75 mass_fin=1 cl=1,6 cd=2,2 cd_linear=2,2 c_gamma=1,1 span=1,1 vortex_span=inf,inf bd_body=0 bd_peduncle=0 bd_fin=0 density=1000 velocity=0,0,0 viscosity=1e-06 added_mass=true downwash=true downwash_form=kutta added_mass_form=ellipse"/>
  </custom>
  <default>
    <joint type="hinge" axis="0 0 1"/>
    <geom contype="0" conaffinity="0" group="1"/>
    <site size="0.005" group="3"/>
  </default>
  <worldbody>
    <light pos="0 0 5" dir="0 0 -1" directional="true"/>
    <body name="body">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 1 0"/>
      <joint name="theta" type="hinge" axis="0 0 1"/>
      <inertial pos="-0.4 0 0" mass="5" diaginertia="0.13333333333333333 0.13333333333333333 0.26666666666666666"/>
      <geom type="ellipsoid" pos="-0.4 0 0" size="0.4 0.064 0.096" rgba="0.35 0.45 0.6 1"/>
      <site name="nose" pos="0 0 0"/>
      <site name="body_qc" pos="-0.2 0 0"/>
      <body name="ped1" pos="-0.8 0 0">
        <joint name="ped1"/>
        <inertial pos="-0.05 0 0" mass="0.75" diaginertia="0.00031250000000000006 0.00031250000000000006 0.0006250000000000001"/>
        <geom type="capsule" fromto="0 0 0 -0.1 0 0" size="0.02" rgba="0.4 0.5 0.65 1"/>
        <body name="fin1" pos="-0.1 0 0">
          <joint name="fin1"/>
          <inertial pos="-0.05 0 0" mass="1" diaginertia="0.00041666666666666675 0.00041666666666666675 0.0008333333333333335"/>
          <geom type="box" pos="-0.05 0 0" size="0.05 0.004 0.06" rgba="0.85 0.55 0.2 1"/>
          <site name="fin1_qc" pos="-0.025 0 0"/>
          <site name="tail" pos="-0.1 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <plugin name="ped1" joint="ped1" plugin="finwing.gait_servo" instance="gait"/>
    <plugin name="fin1" joint="fin2" plugin="finwing.gait_servo" instance="gait"/>
  </actuator>
  <sensor>
    <actuatorfrc name="ped1_torque" actuator="ped1"/>
    <actuatorfrc name="fin1_torque" actuator="fin1"/>
    <framepos name="nose_pos" objtype="site" objname="nose"/>
  </sensor>
</mujoco>
