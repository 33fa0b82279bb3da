<!-- Bad input: the foil sensor names a foil that does not exist. See foil_sensor_foil_unknown.xml.expect. -->
<mujoco model="one_foil">
  <option timestep="0.001" integrator="RK4" gravity="0 0 0"/>
  <!-- This model uses finwing's engine plugins (finwing.*), which live in
       finwing's plugin library libfinwing.so. The finwing program loads it
       itself; any other MuJoCo program must load it first: in C with
       mj_loadPluginLibrary, in Python with mujoco.mj_loadPluginLibrary. The
       finwing option plugin-library prints its absolute path. -->
  <extension>
    <plugin plugin="finwing.medium">
      <instance name="medium">
        <config key="density" value="1000"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.foil">
      <instance name="wing">
        <config key="site" value="wing_qc"/>
        <config key="chord" value="0.1"/>
        <config key="cl" value="1"/>
        <config key="cd" value="2"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.foil_sensor">
      <instance name="wing_forces">
        <config key="foil" value="fin"/>
      </instance>
    </plugin>
  </extension>
  <worldbody>
    <body name="wing">
      <joint name="y" type="slide" axis="0 1 0"/>
      <geom type="box" size="0.05 0.005 0.05" contype="0" conaffinity="0"/>
      <site name="wing_qc" pos="0.025 0 0"/>
    </body>
  </worldbody>
  <sensor>
    <plugin name="wing_forces" plugin="finwing.foil_sensor" instance="wing_forces"/>
  </sensor>
</mujoco>
