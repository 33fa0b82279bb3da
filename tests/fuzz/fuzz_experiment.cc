// Fuzzes the experiment files of `finwing sweep` / `finwing optimize`
// (TOML, sweep::LoadExperiment) and the axis value forms they contain
// (sweep::ParseAxis: ranges, log ranges, lists, units). An accepted
// experiment has axes of finite, distinct values within kMaxAxisValues and a
// canonical plan; an accepted axis honours its count. A bad file must be a
// ConfigError naming the file.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "plugins/config/config.h"
#include "runner/sweep/axis.h"
#include "runner/sweep/experiment.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using finwing::fuzz::AsText;
using finwing::fuzz::Require;
using finwing::fuzz::StartsWith;
namespace sweep = finwing::sweep;

// The file the input is written to (LoadExperiment reads a path).
const std::string& InputPath() {
  static const std::string path =
      (std::filesystem::temp_directory_path() /
       ("finwing_fuzz_experiment_" + std::to_string(getpid()) + ".toml"))
          .string();
  return path;
}

void CheckAxis(const sweep::Axis& axis) {
  Require(!axis.values.empty());
  Require(static_cast<long>(axis.values.size()) <= sweep::kMaxAxisValues);
  std::set<double> seen;
  for (double v : axis.values) {
    Require(std::isfinite(v));
    Require(seen.insert(v).second);
  }
}

// Every line "KEY VALUES" of the input as one axis.
void FuzzAxes(const std::string& text) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const auto space = line.find(' ');
    const std::string key =
        space == std::string::npos ? "omega_hz" : line.substr(0, space);
    const std::string spec =
        space == std::string::npos ? line : line.substr(space + 1);
    try {
      CheckAxis(sweep::ParseAxis(key, spec, "fuzz.toml: axis"));
    } catch (const finwing::ConfigError& e) {
      Require(StartsWith(e.what(), "fuzz.toml: axis"));
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 16 * 1024) return -1;
  const std::string text = AsText(data, size);
  FuzzAxes(text);
  const std::string& path = InputPath();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
  }
  try {
    const sweep::Experiment e = sweep::LoadExperiment(path);
    for (const auto& axis : e.axes) CheckAxis(axis);
    Require(!sweep::CanonicalPlan(e).empty());
  } catch (const finwing::ConfigError& e) {
    Require(StartsWith(e.what(), path));
  }
  return 0;
}
