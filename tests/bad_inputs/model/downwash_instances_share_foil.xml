<!-- Bad input: two downwash instances over one foil. See downwash_instances_share_foil.xml.expect. -->
<mujoco model="two_foils">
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
        <config key="velocity" value="-1,0,0"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.foil">
      <instance name="wing">
        <config key="site" value="wing_qc"/>
        <config key="chord" value="0.1"/>
        <config key="span" value="0.2"/>
        <config key="cl" value="1"/>
        <config key="cd" value="2"/>
      </instance>
      <instance name="tail">
        <config key="site" value="tail_qc"/>
        <config key="chord" value="0.05"/>
        <config key="span" value="0.1"/>
        <config key="cl" value="6"/>
        <config key="cd" value="2"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.downwash">
      <instance name="wake">
        <config key="foils" value="wing,tail"/>
      </instance>
      <instance name="second_wake">
        <config key="foils" value="wing,tail"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.added_mass">
      <instance name="water">
        <config key="foils" value="wing,tail"/>
      </instance>
    </plugin>
  </extension>
  <worldbody>
    <site name="pole"/>
    <body name="wing">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 1 0"/>
      <joint name="theta" type="hinge" axis="0 0 1"/>
      <geom type="box" size="0.05 0.005 0.05" contype="0" conaffinity="0"/>
      <site name="wing_qc" pos="0.025 0 0"/>
      <body name="tail" pos="-0.05 0 0">
        <joint name="tail_hinge" type="hinge" axis="0 0 1"/>
        <geom type="box" size="0.025 0.002 0.025" pos="-0.025 0 0"
              contype="0" conaffinity="0"/>
        <site name="tail_qc" pos="-0.0125 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
