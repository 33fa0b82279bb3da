// The studies of `finwing waveform` (Ch. 2): the shape parameters and costs
// of given input waveforms (Def. 1.7, Sec. 2.2), and the waveforms of least
// cost within families for given mu conditions (Fig. 2.1-2.3).
#pragma once

#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "runner/averaging/input_costs.h"
#include "runner/averaging/study_text.h"
#include "runner/averaging/waveform_optimizer.h"

namespace finwing::averaging {

// kappa, lambda, mu by quadrature and in closed form ((2.2), (2.4), (2.7)),
// their largest difference, and the costs, of the waveforms described by
// KEY=VALUE tokens (gait::ParseInputWaveforms). Throws ConfigError.
nlohmann::json WaveformParameters(const std::vector<std::string>& keys);

struct WaveformOptimizationSettings {
  // The conditions: either a target mu, the upper triangle mu11, mu12, ...,
  // mu1m, mu22, ... row by row, or a JSON file of rows (ConditionsFromJson).
  std::vector<double> mu;
  std::string conditions;
  std::vector<Cost> costs = {Cost::kAmplitude, Cost::kEnergy, Cost::kImpulse};
  std::vector<Family> families = {{Family::Kind::kSquare},
                                  {Family::Kind::kSine},
                                  {Family::Kind::kFourier, 1},
                                  {Family::Kind::kFourier, 3},
                                  {Family::Kind::kFourier, 5}};
  double period = 2 * std::numbers::pi;  // T of the inputs
  int starts = 12;                       // random SLSQP starts per family
  unsigned seed = 1;
  std::string out;   // the output folder
  bool plot = true;  // draw the PNG figures
};

// Optimizes every cost within every family, printing each cost's results as
// they come, and writes optimize.json, costs_<cost>.json,
// waveforms_<cost>.csv and fig_<cost>.png into settings.out. Throws
// ConfigError for bad settings or conditions no waveform satisfies.
void RunWaveformOptimization(const WaveformOptimizationSettings& settings,
                             const Printer& print);

}  // namespace finwing::averaging
