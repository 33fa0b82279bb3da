// `finwing bench`: the step time with finwing's plugins over the step time of
// the same tree in stock MuJoCo (mj_step, no plugins), measured side by side
// in one run, interleaved, medians of several blocks. Both step through the
// same states: the plugin model's own motion, recorded after one second of
// it, is set before every step of both. MuJoCo's own cost depends on the
// state (its sines and cosines cost more at larger joint angles), and a bare
// tree left to coast drifts to other states than the swimming one. A third
// timing, the bare step without the stages finwing's step skips (those
// Simulation switches off at load, plugins/host/stages.h, and the sensors,
// which `finwing run` does not evaluate in its steps), tells what the
// plugins cost from what the skipped stages save.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace finwing::run {

// The names of the benchmark cases, in the order they run.
std::vector<std::string> BenchCaseNames();

struct BenchSettings {
  std::vector<std::string> cases;  // names; empty: all
  int steps = 20000;               // steps per timed block (>= 1)
  int repeats = 7;                 // timed blocks per case (>= 1)
};

// Runs the chosen cases and prints a table to `report`: a header, then one
// row per case as soon as it is timed (time per step of the bare model, of
// the bare model without the skipped stages and of the plugin model, or per
// 30 s run for the full-run case; the median ratios of the plugin model's
// time to each bare one; the skipped stages).
void RunBench(const BenchSettings& settings, std::ostream& report);

}  // namespace finwing::run
