<mujoco>
  <option timestep="0.002" integrator="Euler" gravity="0 0 0" density="1.2"/>
  <custom>
    <text name="finwing:medium" data="density=1.2 allow_mujoco_fluid=true"/>
    <text name="finwing:foil:wing" data="site=qc chord=0.05 span=0.2 law=dickinson"/>
  </custom>
  <worldbody>
    <body name="wing"><freejoint/>
      <geom type="box" size="0.025 0.001 0.1"/>
      <site name="qc" pos="0.0125 0 0"/>
    </body>
  </worldbody>
</mujoco>
