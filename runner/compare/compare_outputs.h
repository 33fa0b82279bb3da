// `finwing compare`: the comparison of compare.h on one fish, reported in a
// few lines and, given an output folder, written to compare.json,
// trajectories.csv and compare.png (docs/analytic.md).
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "runner/compare/compare.h"

namespace finwing::compare {

struct ComparisonSettings {
  std::string fish;               // LoadFish's MODEL_OR_MORPHOLOGY
  std::vector<std::string> gait;  // key=value tokens, after loading the fish
  CompareSettings models;         // its gait is set from `gait`
  std::string out;                // output folder; empty: no files
  bool timing = false;            // also report each model's wall, CPU time
  // Throw ConfigError, after reporting and writing, when the models
  // disagree beyond tolerance.
  bool strict = false;
};

// Loads the fish, compares the models, prints the result to `report` (before
// the plot is drawn), writes the output folder and names its files. A plot
// that cannot be drawn is reported on stderr; the other outputs stand.
// SIGINT or SIGTERM stops it after the step in hand and throws
// assets::Interrupted (nothing is written). Throws ConfigError for bad
// settings; a failed command leaves no output folder.
CompareResult RunComparison(const ComparisonSettings& settings,
                            std::ostream& report);

// The rule of Tolerances as JSON, and one comparison's acceptance:
// distance_swum_bl, tolerances (the rule's and this run's nose tolerance),
// within (each criterion met) and agree.
nlohmann::json TolerancesJson();
nlohmann::json AcceptanceJson(const Acceptance& acceptance);
// The results of both models (and the reference) as compare.json has them.
nlohmann::json ModelsJson(const CompareResult& r);

}  // namespace finwing::compare
