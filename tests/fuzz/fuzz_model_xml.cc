// Fuzzes a whole model file through Simulation::FromXml: MuJoCo's XML parser
// and compiler, then finwing's reading of every finwing.* plugin instance and
// plugin actuator, the plugins' Init/Link, a few hooked steps and Describe.
// Any input must load, or fail with a ConfigError naming the file; a loaded
// model steps or stops with a SimulationError naming the file. Anything else
// (another exception, a crash, a leak, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>

#include "plugins/host/simulation.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using finwing::fuzz::AsText;
using finwing::fuzz::Require;

constexpr const char* kLabel = "fuzz.xml";
// Inputs above this are not interesting for the parser and slow the search.
constexpr size_t kMaxInput = 64 * 1024;
constexpr int kSteps = 3;

bool NamesTheFile(const std::exception& e) {
  return std::string(e.what()).rfind(kLabel, 0) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > kMaxInput) return -1;
  const std::string xml = AsText(data, size);
  std::unique_ptr<finwing::Simulation> sim;
  try {
    sim = finwing::Simulation::FromXml(xml, kLabel);
  } catch (const finwing::ConfigError& e) {
    Require(NamesTheFile(e));
    return 0;
  }
  std::ostringstream os;
  if (sim->plugins().has_medium()) sim->plugins().medium(kLabel).Describe(os);
  for (const auto& p : sim->plugins().instances()) p->Describe(os);
  try {
    for (int i = 0; i < kSteps; ++i) sim->Step();
  } catch (const finwing::SimulationError& e) {
    Require(NamesTheFile(e));
  }
  return 0;
}
