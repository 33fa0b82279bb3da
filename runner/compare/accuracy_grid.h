// `finwing accuracy`'s grid: the comparison of compare.h over 404 gaits.
// A 10 x 10 subsample of App. D.2's grid (experiments/appendix_d2.toml:
// omega_hz linspace(1, 40, 10) x amp_deg linspace(5, 55, 10), sine, psi =
// phase_deg = 90) at mean strokes 0 and 5 deg on the bundled tuna.xml and
// tuna_appendix.xml, plus the text set with L = 2 and 4 pairs (its tail split
// into equal pairs, the pair masses shared evenly) at the generator's default
// gait and at 40 Hz. Each case runs 10 s, means over t >= 2 s, the plugin
// model at the time-step policy's step, and is judged by compare::Judge.
// The cases run on the resumable grid runner of runner/sweep (threads, its
// journal in the output folder: a rerun skips the finished cases).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runner/compare/compare.h"
#include "runner/sweep/grid_runner.h"

namespace finwing::compare {

struct AccuracyCase {
  // "tuna/omega_hz=5.333/amp_deg=10.56/mean_deg=0" (4 significant digits).
  std::string name;
  std::string model;  // tuna, tuna_appendix, text_L2, text_L4
  double omega_hz = 0;
  double amp_deg = 0;
  double mean_deg = 0;
  std::map<std::string, std::string> gait;  // over the model's gait
};

// Every case, in the grid's fixed order: tuna, then tuna_appendix (mean 0
// then 5 deg, frequency, then amplitude fastest), then text_L2, text_L4.
const std::vector<AccuracyCase>& AccuracyCases();

// App. D.2's gait (sine, psi = 90 deg) on `model` (tuna, tuna_appendix).
AccuracyCase AppendixD2Case(const std::string& model, double omega_hz,
                            double amp_deg, double mean_deg);

// The cases whose names any of `patterns` (ECMAScript regular expressions)
// matches somewhere, in grid order; every case for no pattern. Throws
// ConfigError naming --only for a bad expression or one that matches no
// case.
std::vector<AccuracyCase> SelectCases(const std::vector<std::string>& patterns);

// The morphology of the text set with L pairs.
fish::Morphology TextSetWithLinks(int links);

// Each case's results: the journal's columns, in this order.
struct AccuracyRow {
  AccuracyCase c;
  std::string status;              // ok (agree), disagree, diverged
  std::string reason;              // the criteria missed, or why it diverged
  double mean_speed_plugin = 0;    // [m/s]
  double mean_speed_analytic = 0;  // [m/s]
  double mean_speed_rel_err = 0;
  double max_heading_err_rad = 0;
  double max_position_err_bl = 0;
  double position_tolerance_bl = 0;
  double distance_swum_bl = 0;
  double plugin_timestep = 0;  // the last step the policy chose [s]
  double plugin_steps = 0;
};
const std::vector<std::string>& AccuracyColumns();

// Each case's comparison: 10 s averaged from 2 s, compare's initial speed
// and analytic tolerances, no mass-matrix check, no diagnosis.
CompareSettings AccuracyCompareSettings();

struct AccuracySettings {
  std::vector<AccuracyCase> cases;                     // with distinct names
  CompareSettings models = AccuracyCompareSettings();  // its gait unused
  int threads = 1;                                     // >= 1
  std::string out;                                     // the output folder
  std::string models_dir;  // tuna.xml, tuna_appendix.xml; empty: bundled
  bool progress = true;
};

struct AccuracyModel {
  std::string source;      // the file, or the generator's keys
  std::string sha256;      // of the MJCF text
  std::string morphology;  // Morphology::ToConfigString
};

struct AccuracyRun {
  std::vector<AccuracyRow> rows;  // one per case, in the settings' order
  sweep::GridRunReport run;
  std::map<std::string, AccuracyModel> models;  // by name, those run
};

// Runs (or resumes) the cases. Throws ConfigError for bad settings or a
// journal of other settings, other cases or another build.
AccuracyRun RunAccuracyGrid(const AccuracySettings& settings);

}  // namespace finwing::compare
