// A MuJoCo run of a model with vibrational inputs (the vibration plugin):
// the input waveforms and omega set on the plugin, a time step that divides
// the input period and puts the square waves' switches on step boundaries,
// the state set, then RecordRun with period means over the input period.
#pragma once

#include <Eigen/Dense>

#include "plugins/gait/input_waveforms.h"
#include "plugins/host/simulation.h"
#include "plugins/vibration/vibration_plugin.h"
#include "runner/averaging/run_record.h"

namespace finwing::averaging {

struct VibrationRunSettings {
  double omega = 0;  // [1/s] of u = omega v(omega t)
  double duration = 20;
  double max_step = 2e-4;
  double sample = 0;        // 0: min(0.01 s, period / 20)
  Eigen::VectorXd q0, qd0;  // initial state (size nv; empty: zero velocity)
};

struct VibrationRun {
  RunRecord record;
  double period = 0;  // T / omega
  double timestep = 0;
  bool aligned = false;  // the switches fall on step boundaries
};

// Throws ConfigError for bad settings.
VibrationRun RunVibration(Simulation& sim, VibrationPlugin& plugin,
                          const gait::InputWaveforms& inputs,
                          const VibrationRunSettings& settings);

}  // namespace finwing::averaging
