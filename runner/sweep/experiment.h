// Experiments as files: a TOML file names the model, the fixed gait keys,
// the swept axes, the run length and averaging, the steady-state test and
// the solver. Every key is checked; an unknown key, a bad value or a missing
// file is a ConfigError naming the file, the line and the key. Example
// (experiments/appendix_d2.toml):
//
//   name = "appendix_d2"
//   [model]
//   preset = "appendix"          # or morphology = "fish.toml" or
//                                # file = "model.xml" (MJCF; relative paths
//                                # are relative to the experiment file)
//   [model.set]                  # morphology overrides (morphology.h keys)
//   added_mass = true
//   [gait]                       # fixed gait keys (plugins/gait/gait.h)
//   phase_deg = 90
//   [[axis]]                     # swept axes, in grid order (last fastest)
//   key = "omega_hz"             # a gait key or a morphology key; a vector
//   values = "1:40:100"          # morphology key by element: "cl[1]"
//   [run]
//   mode = "steady"              # steady | fixed (the dissertation's)
//   duration = 30                # fixed: run length [s]
//   average_from = 10            # fixed: whole-period means after this [s]
//   max_time = 30                # steady: the longest run [s]
//   initial_speed = 0.3          # [m/s]
//   [steady]                     # steady_state.h (rtol, speed_atol, ...)
//   [solver]
//   integrator = "RK4"           # RK4 | Euler
//   steps_per_period = 48        # the time-step policy
//   max_stroke_step = 0.03       # (runner/run/timestep_policy.h) [rad]
//   time_constant_fraction = 0.5 # [-]
//   max_timestep = 0.001         # [s] upper bound (default: the model's)
//   timestep = 0.001             # a fixed time step [s] instead
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "plugins/host/simulation.h"
#include "runner/run/timestep_policy.h"
#include "runner/sweep/axis.h"
#include "runner/sweep/steady_state.h"

namespace finwing::sweep {

struct RunPlan {
  bool fixed_horizon = false;
  double duration = 30;        // [s] fixed horizon (App. D.2)
  double average_from = 10;    // [s]
  double max_time = 30;        // [s] steady-state mode
  double initial_speed = 0.3;  // [m/s] (App. D.2)
  SteadyStateCriterion steady;
  run::TimestepPolicy timestep_policy;
  std::optional<double> timestep;  // fixed dt [s]
  Integrator integrator = Integrator::kRK4;
};

struct Experiment {
  std::string path;  // the file
  std::string text;  // its content (part of the fingerprint)
  std::string name;
  std::string description;
  // The model: a morphology (preset, optionally a TOML morphology file,
  // overrides) or an MJCF file.
  std::string preset;           // text | appendix | carangiform | anguilliform
  std::string morphology_file;  // resolved path, or empty
  std::string model_file;       // resolved MJCF path, or empty
  std::map<std::string, std::string> morphology_set;
  std::map<std::string, std::string> gait;  // fixed gait keys
  std::vector<Axis> axes;
  RunPlan run;
};

// Reads and checks an experiment file. Throws ConfigError.
Experiment LoadExperiment(const std::string& path);

// A canonical text of everything that changes results (for fingerprints).
std::string CanonicalPlan(const Experiment& e);

}  // namespace finwing::sweep
