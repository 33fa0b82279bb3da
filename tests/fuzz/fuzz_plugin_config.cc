// Fuzzes the plugin configuration itself, past MuJoCo's XML compiler: a
// compiled two-foil model whose five finwing texts (medium, two foils,
// downwash, added mass) get their data from the input, one line each, then
// PluginSet::FromModel (every plugin's Init and Link), Describe and a few
// hooked steps. Skipping the compiler makes it some hundred times faster than
// fuzz_model_xml, so it reaches deeper into each plugin's keys. Any input
// must load or fail with a ConfigError naming the file and a finwing text;
// a loaded model steps or stops with a SimulationError naming the file.
#include <cstddef>
#include <cstdint>
#include <cstring>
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
// Room for each text's data in the template (its placeholder length).
constexpr size_t kRoom = 1024;

std::string TemplateXml() {
  const std::string room(kRoom, 'x');
  std::string texts;
  for (const char* name :
       {"finwing:medium", "finwing:foil:front", "finwing:foil:back",
        "finwing:downwash:wake", "finwing:added_mass:am"}) {
    texts +=
        std::string("<text name=\"") + name + "\" data=\"" + room + "\"/>\n";
  }
  return R"(<mujoco model="two_foils">
  <option timestep="0.001" integrator="RK4" gravity="0 0 0"/>
  <custom>)" +
         texts +
         R"(</custom>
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

// The compiled template; its texts are overwritten for each input.
mjModel* Template() {
  static mjModel* m = [] {
    char error[1000] = "";
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    const std::string xml = TemplateXml();
    mj_addBufferVFS(&vfs, "t.xml", xml.data(), static_cast<int>(xml.size()));
    mjModel* model = mj_loadXML("t.xml", &vfs, error, sizeof(error));
    mj_deleteVFS(&vfs);
    Require(model != nullptr && model->ntext == 5);
    return model;
  }();
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  mjModel* m = Template();
  std::istringstream lines(AsText(data, size));
  for (int i = 0; i < m->ntext; ++i) {
    std::string line;
    std::getline(lines, line);
    if (line.size() > kRoom) line.resize(kRoom);
    // A NUL inside the data ends it, as it would in MuJoCo's text_data.
    std::memcpy(m->text_data + m->text_adr[i], line.c_str(), line.size() + 1);
  }
  std::unique_ptr<finwing::Simulation> sim;
  try {
    sim = finwing::Simulation::FromModel(m, kLabel);
  } catch (const finwing::ConfigError& e) {
    Require(StartsWith(e.what(), kLabel));
    return 0;
  }
  std::ostringstream os;
  sim->plugins().medium(kLabel).Describe(os);
  for (const auto& p : sim->plugins().instances()) p->Describe(os);
  try {
    for (int i = 0; i < kSteps; ++i) sim->Step();
  } catch (const finwing::SimulationError& e) {
    Require(StartsWith(e.what(), kLabel));
  }
  return 0;
}
