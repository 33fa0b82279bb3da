// The study of `finwing averaging` (Sec. 2.5): the equilibrium conditions
// (2.18) of a model with vibrational inputs at a configuration, from
// numerical symmetric products; the family of mu that satisfy them; the
// waveforms of least energy and amplitude (Theorems 2.6, 2.7, Fig. 2.5) with
// the stability of the averaged equilibrium; and MuJoCo runs with them
// against the averaged dynamics (Fig. 2.6).
#pragma once

#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "runner/averaging/input_costs.h"
#include "runner/averaging/study_text.h"
#include "runner/averaging/waveform_optimizer.h"

namespace finwing::averaging {

struct AveragingStudySettings {
  std::string model;                // MJCF file, hinges and slides only
  std::vector<std::string> inputs;  // input joints
  std::string at;  // the configuration, JOINT=VALUE,... over qpos0
  bool absolute_angles = false;  // also the rows in absolute link angles
  double step = 1e-3;  // finite-difference step h along g_j [m or rad]
  std::vector<Cost> costs = {Cost::kEnergy, Cost::kAmplitude};
  std::vector<Family> families = {{Family::Kind::kSquare},
                                  {Family::Kind::kSine},
                                  {Family::Kind::kFourier, 1},
                                  {Family::Kind::kFourier, 3},
                                  {Family::Kind::kFourier, 5}};
  double period = 2 * std::numbers::pi;  // T of the input waveforms v
  // The output folder; empty: no files and no run.
  std::string out;
  bool simulate = true;    // the MuJoCo runs (with `out`)
  double omega = 0;        // [1/s] of u = omega v(omega t); 0: the plugin's
  double duration = 20;    // simulated time [s]
  std::string initial;     // the runs' initial configuration; empty: qpos0
  double max_step = 2e-4;  // largest MuJoCo time step [s]
  double averaged_step = 1e-3;  // RK4 step of the averaged system [s]
  int last_periods = 10;        // periods at the end for the mean
  bool plot = true;             // draw the PNG figures
  bool progress = true;         // progress bars on stderr
};

// Runs the study, printing the conditions, the solutions and each candidate
// waveform as it goes. With `out` it writes averaging.json (the returned
// JSON), optimal_waveforms.csv, the runs' CSV files and the figures; the
// folder is removed again if the study fails. Throws ConfigError for bad
// settings or a model without the study's structure.
nlohmann::json RunAveragingStudy(const AveragingStudySettings& settings,
                                 const Printer& print);

}  // namespace finwing::averaging
