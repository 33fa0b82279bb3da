// Small MJCF models built in the tests.
#pragma once

#include <sstream>
#include <string>

namespace finwing::test {

// "k=v k2=v2" as <config key="k" value="v"/><config key="k2" value="v2"/>;
// a token without '=' becomes <config key="TOKEN"/>, without the value
// MuJoCo requires (a malformed configuration on purpose).
inline std::string Config(const std::string& data) {
  std::istringstream in(data);
  std::string token, out;
  while (in >> token) {
    const auto eq = token.find('=');
    if (eq == std::string::npos) {
      out += "<config key=\"" + token + "\"/>";
    } else {
      out += "<config key=\"" + token.substr(0, eq) + "\" value=\"" +
             token.substr(eq + 1) + "\"/>";
    }
  }
  return out;
}

// One instance `name` of finwing's plugin `cls` ("foil", "added_mass", ...)
// configured by `data` ("k=v ..."), as a <plugin> element of <extension>.
inline std::string Plugin(const std::string& cls, const std::string& name,
                          const std::string& data) {
  return "<plugin plugin=\"finwing." + cls + "\"><instance name=\"" + name +
         "\">" + Config(data) + "</instance></plugin>";
}

// One foil body with the given joints ("x", "y", "z" hinge at the site, or
// any combination), quarter-chord site at the body origin, chord axis +x.
// `foil` is the configuration of the foil instance "wing" and `medium` that
// of the finwing.medium instance "medium" ("k=v ..."; an empty `medium`
// leaves the medium out); `extra_plugins` (e.g. Plugin("added_mass", "am",
// "foils=wing")) is appended inside <extension>.
inline std::string OneFoilModel(const std::string& joints,
                                const std::string& foil,
                                const std::string& medium = "density=1000",
                                const std::string& extra_plugins = "",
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
  <extension>
    )" + (medium.empty() ? "" : Plugin("medium", "medium", medium)) +
         R"(
    )" + Plugin("foil", "wing", foil) +
         R"(
    )" + extra_plugins +
         R"(
  </extension>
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
