// `finwing phase-sweep`: the phase of one prescribed joint swept, the net
// force impulse per gait period at each phase (Fig. 3.10 for the Table 3.2
// foil) written to CSV, JSON and a plot.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace finwing::run {

struct PhaseSweepSettings {
  std::string model;               // MJCF with a gait servo
  std::string joint = "theta";     // the servo's joint whose phase varies
  std::vector<double> phases_deg;  // phi of (3.22) [deg]
  double periods = 5;              // full gait periods per phase (>= 1)
  std::vector<std::string> gait;   // other gait overrides, key=value tokens
  std::string out;                 // output folder
  bool plot = true;                // also phase_sweep.png
};

// The values of `text`: "start:stop:count" (count values, both ends
// included) or a list "a,b,c". Throws ConfigError naming `option`.
std::vector<double> ParseValueList(const std::string& text,
                                   const std::string& option);

// Runs the model once per phase, printing each phase's net impulse per
// period to `report` as it is done, then writes phase_sweep.csv,
// phase_sweep_impulses.csv (cumulative impulse at each period's end),
// phase_sweep.json and the plot. Throws ConfigError for a model without a
// gait servo, a joint it does not drive or a phase_deg gait override.
void RunPhaseSweep(const PhaseSweepSettings& settings, std::ostream& report);

}  // namespace finwing::run
