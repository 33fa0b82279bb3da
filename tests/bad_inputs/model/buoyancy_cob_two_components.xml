<!-- Bad input: a centre of buoyancy of two numbers. See buoyancy_cob_two_components.xml.expect. -->
<mujoco model="hull">
  <option timestep="0.001" gravity="0 0 -9.81"/>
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
    <plugin plugin="finwing.buoyancy">
      <instance name="hull_buoyancy">
        <config key="body" value="hull"/>
        <config key="volume" value="0.0004"/>
        <config key="cob" value="0,0.01"/>
      </instance>
    </plugin>
  </extension>
  <worldbody>
    <body name="hull">
      <joint name="z" type="slide" axis="0 0 1"/>
      <joint name="pitch" type="hinge" axis="0 1 0"/>
      <geom type="box" size="0.1 0.05 0.02" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>
