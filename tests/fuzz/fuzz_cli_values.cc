// Fuzzes the parsers of command-line values (ParsePairs in
// plugins/config/config.h, ParseIntegrator in plugins/host/simulation.h):
// key=value tokens (--gait, --set) and the integrator name. The input is the
// tokens, one a line. Accepted pairs must have a non-empty key without '=' and
// a non-empty value, one per key; a bad token must be a ConfigError naming the
// option.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "plugins/config/config.h"
#include "plugins/host/simulation.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using finwing::fuzz::AsText;
using finwing::fuzz::Require;
using finwing::fuzz::StartsWith;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> tokens;
  std::istringstream lines(AsText(data, size));
  for (std::string line; std::getline(lines, line);) tokens.push_back(line);

  try {
    const auto pairs = finwing::ParsePairs(tokens, "--gait");
    Require(pairs.size() == tokens.size());
    for (const auto& [key, value] : pairs) {
      Require(!key.empty() && key.find('=') == std::string::npos);
      Require(!value.empty());
    }
  } catch (const finwing::ConfigError& e) {
    Require(StartsWith(e.what(), "--gait: "));
  }
  for (const auto& token : tokens) {
    try {
      finwing::ParseIntegrator(token, "integrator");
    } catch (const finwing::ConfigError& e) {
      Require(StartsWith(e.what(), "integrator: "));
    }
  }
  return 0;
}
