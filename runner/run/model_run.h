// `finwing run`: one run of a model file with its gait, reported in two lines
// and, given an output folder, written to timeseries.csv and summary.json.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "runner/run/gait_run.h"

namespace finwing::run {

// The keys are declared once, in ModelRunKeys().
struct ModelRunSettings {
  std::string model;              // MJCF file
  std::vector<std::string> gait;  // key=value tokens, after loading the model
  // Its gait and record are set from the other fields.
  RunSettings run;
  std::string out;     // output folder; empty: no files
  bool quiet = false;  // no progress bar
};

// The keys of `finwing run`: the model, RunKeys() and out.
const RequestKeys<ModelRunSettings>& ModelRunKeys();

// Loads and runs the model, prints the gait and the summary line to `report`
// as soon as the run ends, then writes the output folder (if any) and names
// its files. SIGINT or SIGTERM stops the run after the step in hand: it
// keeps the time series so far in the output folder (if any) and throws
// assets::Interrupted saying so. Throws ConfigError for bad settings,
// SimulationError when the simulation fails; a failed command leaves no
// output folder.
RunSummary RunModel(const ModelRunSettings& settings, std::ostream& report);

}  // namespace finwing::run
