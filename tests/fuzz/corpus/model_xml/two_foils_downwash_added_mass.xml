<mujoco model="two_foils">
  <option timestep="0.001" integrator="RK4" gravity="0 0 0"/>
  <custom>
    <text name="finwing:medium" data="density=1000 velocity=-1,0.2,0 viscosity=1e-6"/>
    <text name="finwing:foil:front" data="site=front_qc chord=0.1 span=0.2 cl=1 cd=2 cd_linear=0.1 bd=0.001"/>
    <text name="finwing:foil:back" data="site=back_qc chord=0.1 span=0.2 law=flat_plate cl=6 cd=2 cd0=0.05"/>
    <text name="finwing:downwash:wake" data="foils=front,back c_gamma=1,1 form=eq331"/>
    <text name="finwing:added_mass:am" data="foils=front,back form=flat_plate"/>
  </custom>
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
