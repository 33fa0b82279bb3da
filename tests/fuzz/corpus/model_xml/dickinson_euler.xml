<mujoco>
  <option timestep="0.002" integrator="Euler" gravity="0 0 0" density="1.2"/>
  <extension>
    <plugin plugin="finwing.medium">
      <instance name="medium">
        <config key="density" value="1.2"/>
        <config key="allow_mujoco_fluid" value="true"/>
      </instance>
    </plugin>
    <plugin plugin="finwing.foil">
      <instance name="wing">
        <config key="site" value="qc"/>
        <config key="chord" value="0.05"/>
        <config key="span" value="0.2"/>
        <config key="law" value="dickinson"/>
      </instance>
    </plugin>
  </extension>
  <worldbody>
    <body name="wing"><freejoint/>
      <geom type="box" size="0.025 0.001 0.1"/>
      <site name="qc" pos="0.0125 0 0"/>
    </body>
  </worldbody>
</mujoco>
