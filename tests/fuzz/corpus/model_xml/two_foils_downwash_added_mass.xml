<mujoco model="two_foils">
  <option timestep="0.001" integrator="RK4" gravity="0 0 0"/>
  <extension>
    <plugin plugin="finwing.medium">
      <instance name="medium">
        <config key="density" value="1000"/>
        <config key="velocity" value="-1,0.2,0"/>
        <config key="viscosity" value="1e-6"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.foil">
      <instance name="front">
        <config key="site" value="front_qc"/>
        <config key="chord" value="0.1"/>
        <config key="span" value="0.2"/>
        <config key="cl" value="1"/>
        <config key="cd" value="2"/>
        <config key="cd_linear" value="0.1"/>
        <config key="bd" value="0.001"/>
      </instance>
      <instance name="back">
        <config key="site" value="back_qc"/>
        <config key="chord" value="0.1"/>
        <config key="span" value="0.2"/>
        <config key="law" value="flat_plate"/>
        <config key="cl" value="6"/>
        <config key="cd" value="2"/>
        <config key="cd0" value="0.05"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.downwash">
      <instance name="wake">
        <config key="foils" value="front,back"/>
        <config key="c_gamma" value="1,1"/>
        <config key="form" value="eq331"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.added_mass">
      <instance name="am">
        <config key="foils" value="front,back"/>
        <config key="form" value="flat_plate"/>
      </instance>
    </plugin>
  </extension>
  <worldbody>
    <body name="front">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 1 0"/>
      <joint name="theta" type="hinge" axis="0 0 1"/>
      <geom type="box" size="0.05 0.005 0.05" contype="0" conaffinity="0"/>
      <site name="front_qc" pos="0.025 0 0"/>
      <body name="back" pos="-0.1 0 0">
        <joint name="hinge" type="hinge" axis="0 0 1"/>
        <geom type="box" size="0.05 0.005 0.05" contype="0" conaffinity="0"/>
        <site name="back_qc" pos="0.025 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
