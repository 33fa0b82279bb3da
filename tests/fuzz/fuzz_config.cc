// Fuzzes the strict key=value parser of plugin configuration (Config, the
// data of <text name="finwing:CLASS:INSTANCE">) through every accessor a
// plugin uses, and the number and list helpers under it. Any input must give
// either a value that honours its declared range or a ConfigError whose
// message names where the configuration came from and the key.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "plugins/config/config.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using finwing::fuzz::AsText;
using finwing::fuzz::Require;
using finwing::fuzz::StartsWith;

constexpr const char* kWhere = "fuzz.xml: finwing.foil instance 'f'";

// Runs one accessor; a ConfigError must name the file and, when the key is
// given, the key.
void Read(const std::string& key, const std::function<void()>& accessor) {
  try {
    accessor();
  } catch (const finwing::ConfigError& e) {
    const std::string msg = e.what();
    Require(StartsWith(msg, kWhere));
    Require(key.empty() || msg.find("'" + key + "'") != std::string::npos);
  }
}

void CheckHelpers(const std::string& text) {
  for (bool allow_inf : {false, true}) {
    const auto v = finwing::ParseNumber(text, allow_inf);
    if (v) Require(!std::isnan(*v) && (allow_inf || std::isfinite(*v)));
  }
  // SplitList is a lossless split: joining the items gives the text back.
  const auto items = finwing::SplitList(text);
  std::string joined;
  for (size_t i = 0; i < items.size(); ++i) {
    joined += (i ? "," : "") + items[i];
  }
  Require(joined == text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = AsText(data, size);
  CheckHelpers(text);
  std::unique_ptr<finwing::Config> config;
  Read("", [&] { config = std::make_unique<finwing::Config>(kWhere, text); });
  if (!config) return 0;
  using finwing::Range;
  Read("chord", [&] {
    const Range range = Range::Positive();
    Require(range.Contains(config->Number("chord", 1.0, range, "m")));
  });
  Read("cl", [&] {
    const Range range = Range::Closed(0, 100);
    Require(range.Contains(config->RequiredNumber("cl", range, "")));
  });
  Read("vortex_span", [&] {
    const Range range = Range::Positive();
    for (double v : config->NumberList("vortex_span", {1.0}, 3, range, "m",
                                       /*allow_inf=*/true)) {
      Require(range.Contains(v));
    }
  });
  Read("c_gamma", [&] {
    Require(!config->NumberList("c_gamma", {1.0}, 0, Range::NonNegative(), "")
                 .empty());
  });
  Read("law", [&] {
    const std::string law =
        config->Choice("law", "allen", {"allen", "flat_plate", "dickinson"});
    Require(law == "allen" || law == "flat_plate" || law == "dickinson");
  });
  Read("foils", [&] {
    for (const auto& name : config->RequiredList("foils")) {
      Require(!name.empty());
    }
  });
  Read("site", [&] { Require(!config->RequiredString("site").empty()); });
  Read("allow", [&] { config->Bool("allow", false); });
  Read("note", [&] { config->String("note", ""); });
  Read("", [&] {
    config->Finish({"chord", "cl", "vortex_span", "c_gamma", "law", "foils",
                    "site", "allow", "note", "unused"});
  });
  return 0;
}
