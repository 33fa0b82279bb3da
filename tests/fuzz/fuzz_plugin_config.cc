// Fuzzes the plugin configuration itself, past MuJoCo's XML compiler: a
// compiled two-foil model whose five finwing instances (medium, two foils,
// downwash, added mass) get their <config> values from the input, one line
// of "key=value" tokens each, written into the model's plugin attributes;
// then mj_makeData (every plugin's Init and Link), Describe and a few steps.
// Skipping the compiler makes it some hundred times faster than
// fuzz_model_xml, so it reaches deeper into each plugin's keys. Any input
// must load or fail with a ConfigError naming the file and the instance; a
// loaded model steps or stops with a SimulationError naming the file.
#include <mujoco/mjplugin.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "plugins/host/simulation.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using finwing::fuzz::AsText;
using finwing::fuzz::Require;
using finwing::fuzz::StartsWith;

constexpr const char* kLabel = "fuzz.xml";
constexpr int kSteps = 3;
constexpr int kInstances = 5;
// Room for every instance's values together: the template's viscosity is
// written with this many digits, all of it a valid number.
constexpr size_t kRoom = 4096;

std::string TemplateXml() {
  const std::string viscosity = "0.000001" + std::string(kRoom, '0');
  return R"(<mujoco model="two_foils">
  <option timestep="0.001" integrator="RK4" gravity="0 0 0"/>
  <extension>
    <plugin plugin="finwing.medium"><instance name="medium">
      <config key="density" value="1000"/>
      <config key="viscosity" value=")" +
         viscosity + R"("/>
    </instance></plugin>
    <plugin plugin="finwing.foil">
      <instance name="front"><config key="site" value="front_qc"/>
        <config key="chord" value="0.1"/><config key="cl" value="1"/>
        <config key="cd" value="1"/></instance>
      <instance name="back"><config key="site" value="back_qc"/>
        <config key="chord" value="0.1"/><config key="cl" value="1"/>
        <config key="cd" value="1"/></instance>
    </plugin>
    <plugin plugin="finwing.downwash"><instance name="wake">
      <config key="foils" value="front,back"/></instance></plugin>
    <plugin plugin="finwing.added_mass"><instance name="am">
      <config key="foils" value="front,back"/></instance></plugin>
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
    <site name="world_site"/>
  </worldbody>
</mujoco>)";
}

// The compiled template; its plugin attributes are rewritten for each input.
mjModel* Template() {
  static mjModel* m = [] {
    char error[1000] = "";
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    const std::string xml = TemplateXml();
    mj_addBufferVFS(&vfs, "t.xml", xml.data(), static_cast<int>(xml.size()));
    mjModel* model = mj_loadXML("t.xml", &vfs, error, sizeof(error));
    mj_deleteVFS(&vfs);
    Require(model != nullptr && model->nplugin == kInstances);
    return model;
  }();
  return m;
}

// "k=v k2=v2" as a map; tokens without '=' carry no value.
std::map<std::string, std::string> Tokens(const std::string& line) {
  std::map<std::string, std::string> out;
  std::istringstream in(line);
  std::string token;
  while (in >> token) {
    const auto eq = token.find('=');
    if (eq != std::string::npos)
      out[token.substr(0, eq)] = token.substr(eq + 1);
  }
  return out;
}

// Writes the attributes of every instance anew, in MuJoCo's layout: per
// instance, the value of each declared key in order, NUL-terminated (empty
// for a key not given). False when they do not fit the template's room.
bool WriteAttributes(mjModel* m, const std::string& input) {
  std::istringstream lines(input);
  std::string flat;
  for (int i = 0; i < kInstances; ++i) {
    std::string line;
    std::getline(lines, line);
    const auto values = Tokens(line);
    const mjpPlugin* plugin = mjp_getPluginAtSlot(m->plugin[i]);
    m->plugin_attradr[i] = static_cast<int>(flat.size());
    for (int k = 0; k < plugin->nattribute; ++k) {
      const auto it = values.find(plugin->attributes[k]);
      // A NUL inside a value ends it, as it would in MuJoCo's attributes.
      if (it != values.end()) flat += it->second.c_str();
      flat += '\0';
    }
  }
  if (flat.size() > static_cast<size_t>(m->npluginattr)) return false;
  std::memcpy(m->plugin_attr, flat.data(), flat.size());
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  mjModel* m = Template();
  if (!WriteAttributes(m, AsText(data, size))) return 0;
  std::unique_ptr<finwing::Simulation> sim;
  try {
    sim = finwing::Simulation::FromModel(m, kLabel);
  } catch (const finwing::ConfigError& e) {
    Require(StartsWith(e.what(), kLabel));
    return 0;
  }
  std::ostringstream os;
  for (const auto& p : sim->plugins().instances()) p->Describe(os);
  try {
    for (int i = 0; i < kSteps; ++i) sim->Step();
  } catch (const finwing::SimulationError& e) {
    Require(StartsWith(e.what(), kLabel));
  }
  return 0;
}
