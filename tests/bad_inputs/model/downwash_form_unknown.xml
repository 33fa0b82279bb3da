<!-- Bad input: a downwash form finwing does not have. See downwash_form_unknown.xml.expect. -->
<mujoco model="two_foils">
  <option timestep="0.001" integrator="RK4" gravity="0 0 0"/>
  <custom>
    <text name="finwing:medium" data="density=1000 velocity=-1,0,0"/>
    <text name="finwing:foil:wing" data="site=wing_qc chord=0.1 span=0.2 cl=1 cd=2"/>
    <text name="finwing:foil:tail" data="site=tail_qc chord=0.05 span=0.1 cl=6 cd=2"/>
    <text name="finwing:downwash:wake" data="foils=wing,tail form=lifting_line"/>
    <text name="finwing:added_mass:water" data="foils=wing,tail"/>
  </custom>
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
