// Small MJCF models built in the tests.
#pragma once

#include <string>

namespace finwing::test {

// One foil body with the given joints ("x", "y", "z" hinge at the site, or
// any combination), quarter-chord site at the body origin, chord axis +x.
// `foil` is the data of <text name="finwing:foil:wing">, `medium` that of
// finwing:medium; `extra_custom` is appended inside <custom>.
inline std::string OneFoilModel(const std::string& joints,
                                const std::string& foil,
                                const std::string& medium = "density=1000",
                                const std::string& extra_custom = "",
                                const std::string& option = "",
                                double mass = 1.0, double izz = 0.01) {
  std::string j;
  if (joints.find('x') != std::string::npos) {
    j += R"(<joint name="x" type="slide" axis="1 0 0"/>)";
  }
  if (joints.find('y') != std::string::npos) {
    j += R"(<joint name="y" type="slide" axis="0 1 0"/>)";
  }
  if (joints.find('z') != std::string::npos) {
    j += R"(<joint name="theta" type="hinge" axis="0 0 1"/>)";
  }
  const std::string inertia = std::to_string(izz / 2) + " " +
                              std::to_string(izz / 2) + " " +
                              std::to_string(izz);
  return R"(<mujoco model="one_foil">
  <option timestep="0.001" integrator="RK4" gravity="0 0 0" )" +
         option + R"(/>
  <custom>
    <text name="finwing:medium" data=")" +
         medium + R"("/>
    <text name="finwing:foil:wing" data=")" +
         foil + R"("/>
    )" + extra_custom +
         R"(
  </custom>
  <worldbody>
    <body name="wing">
      )" +
         j +
         R"(
      <inertial pos="0 0 0" mass=")" +
         std::to_string(mass) + R"(" diaginertia=")" + inertia + R"("/>
      <geom type="box" size="0.05 0.005 0.05" contype="0" conaffinity="0"/>
      <site name="wing_qc" pos="0 0 0"/>
    </body>
  </worldbody>
</mujoco>)";
}

}  // namespace finwing::test
