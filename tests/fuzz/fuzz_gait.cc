// Fuzzes gait specifications (gait::ParseGait: the finwing.gait_servo
// configuration of a model and `--gait key=value` on the command line) over
// layouts of one to eight coordinates, hinges or slides, fish pairs or not.
// The first input byte picks the layout, the second which coordinates are
// hinges, the rest is the key=value text. A gait that parses must give finite
// paths, and its canonical text (Gait::ToString) must parse back to the same
// canonical text; a bad one must be a ConfigError naming where the text came
// from.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "plugins/gait/gait.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using finwing::fuzz::AsText;
using finwing::fuzz::Require;
using finwing::fuzz::StartsWith;

constexpr const char* kWhere = "fuzz.xml: finwing.gait_servo instance 's'";

// Parses `text`; nullopt-like false when it is a ConfigError (checked).
bool Parse(const std::string& text, const finwing::gait::GaitLayout& layout,
           finwing::gait::Gait* gait) {
  try {
    finwing::Config config(kWhere, text);
    *gait = finwing::gait::ParseGait(config, layout);
    return true;
  } catch (const finwing::ConfigError& e) {
    Require(StartsWith(e.what(), kWhere));
    return false;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return -1;
  finwing::gait::GaitLayout layout;
  const size_t n = 1 + data[0] % 8;
  layout.pairs = (data[0] & 0x80) != 0 && n % 2 == 0;
  for (size_t k = 0; k < n; ++k) layout.angular.push_back((data[1] >> k) & 1);
  const std::string text = AsText(data + 2, size - 2);

  finwing::gait::Gait gait;
  if (!Parse(text, layout, &gait)) return 0;
  Require(gait.omega > 0 && std::isfinite(gait.period()));
  const auto paths = gait.Waveforms();
  Require(paths.size() == n);
  for (const auto& path : paths) {
    for (double t : {0.0, 0.37 * gait.period(), 0.9 * gait.period()}) {
      const auto s = path->At(t);
      Require(std::isfinite(s.value) && std::isfinite(s.rate) &&
              std::isfinite(s.accel));
    }
  }
  // The canonical text is what `finwing run` prints and records: it must
  // read back, to itself.
  const std::string canonical = gait.ToString(layout);
  finwing::gait::Gait again;
  Require(Parse(canonical, layout, &again));
  Require(again.ToString(layout) == canonical);
  return 0;
}
