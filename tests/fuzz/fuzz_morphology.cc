// Fuzzes fish morphology files (TOML, `finwing model fish --morphology`):
// fish::LoadMorphologyFile, then for a morphology it accepts, the key=value
// form it writes (ToConfigString) read back by Morphology::FromConfig, and
// the MJCF the generator writes from it, which must load with its plugins.
// A bad file must be a ConfigError naming the file.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "models/generator/fish_generator.h"
#include "models/generator/morphology.h"
#include "plugins/host/simulation.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using finwing::fuzz::AsText;
using finwing::fuzz::Require;
using finwing::fuzz::StartsWith;

// The file the input is written to (LoadMorphologyFile reads a path).
const std::string& InputPath() {
  static const std::string path =
      (std::filesystem::temp_directory_path() /
       ("finwing_fuzz_morphology_" + std::to_string(getpid()) + ".toml"))
          .string();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 16 * 1024) return -1;
  const std::string& path = InputPath();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << AsText(data, size);
  }
  finwing::fish::Morphology m;
  try {
    m = finwing::fish::LoadMorphologyFile(path);
  } catch (const finwing::ConfigError& e) {
    Require(StartsWith(e.what(), path));
    return 0;
  }
  // The key=value form reads back to itself.
  const std::string text = m.ToConfigString();
  finwing::Config config("fuzz: morphology", text);
  const std::string again =
      finwing::fish::Morphology::FromConfig(config).ToConfigString();
  Require(again == text);
  // An accepted morphology makes a model that loads.
  const std::string xml =
      finwing::fish::FishMjcf(m, finwing::fish::FishModelOptions());
  try {
    finwing::Simulation::FromXml(xml, "generated.xml");
  } catch (const finwing::ConfigError& e) {
    __builtin_trap();
  }
  return 0;
}
