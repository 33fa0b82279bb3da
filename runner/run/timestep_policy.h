// The one time-step policy of every command that steps a model (run, sweep,
// compare, phase-sweep, tunnel, render, bench): a fixed RK4 step chosen from
// the gait's period and the model's fastest time constant, with the model's
// own timestep only as an upper bound, and checked while the run goes on.
//
// With a gait of period T the step is dt = T / (n d): a whole number n of
// steps per period, so that every period ends exactly on a step, and d the
// divisor (1; 2 halves every step for convergence checks). n is the least
// whole number with
//   n >= min_steps_per_period          RK4 resolves the period's harmonics;
//   T / n <= max_timestep              the model's timestep, or a given bound;
//   r_max T / n <= max_stroke_step     r_max the largest coordinate rate of
//                                      the gait's paths: the stroke angle one
//                                      step sweeps (large strokes with added
//                                      mass need it);
//   T / n <= c tau_min                 tau_min the fastest time constant of
//                                      the free dofs, c =
//                                      time_constant_fraction.
// Without a gait, dt = min(max_timestep, c tau_min).
//
// tau_min = 1 / max |lambda| over the eigenvalues lambda of the linearised
// dynamics of the dofs no servo prescribes, d(q, qdot)/dt by central
// differences of the whole forward pass (fluid forces, added mass, servo).
// The fluid's damping grows with the speed, so the check is repeated at the
// ends of periods 1, 2, 4, 8, ...: when the state has a faster time constant
// than the step allows, the run continues from that period on with the
// shorter step. The summary lists every step used.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "plugins/host/simulation.h"

namespace finwing::run {

// Calibrated on App. D.2 (runner/sweep/test/sweep_steady_test.cc): halving
// dt moves the mean speeds by less than 0.1 %.
struct TimestepPolicy {
  int min_steps_per_period = 48;  // [-], [4, 1e6]
  double max_stroke_step = 0.03;  // [rad], > 0
  double time_constant_fraction =
      0.5;                  // c [-], (0, 2.7]: RK4 is stable to 2.78
  double max_timestep = 0;  // [s]; 0: the model's opt.timestep
  int divisor = 1;          // [1, 1024]
};

// What chose a step.
enum class TimestepRule {
  kOverride,      // --timestep
  kPeriod,        // min_steps_per_period
  kUpperBound,    // max_timestep
  kStroke,        // max_stroke_step
  kTimeConstant,  // time_constant_fraction tau_min
};
const char* TimestepRuleName(TimestepRule rule);

struct TimestepChoice {
  double timestep = 0;        // [s]
  long steps_per_period = 0;  // n d; 0 without a gait
  TimestepRule rule = TimestepRule::kUpperBound;
  double time_constant = std::numeric_limits<double>::infinity();  // [s]
};

// The step from the rules above; the upper bound is policy.max_timestep, or
// model_timestep when that is 0. period 0: no gait. Throws ConfigError when
// it would take more than 1e6 steps a period or a step below 1e-7 s.
TimestepChoice ChooseTimestep(double period, double max_path_rate,
                              double time_constant, double model_timestep,
                              const TimestepPolicy& policy);

// The dofs of m that are not in `prescribed`, in order.
std::vector<int> FreeDofs(const mjModel* m, const std::vector<int>& prescribed);

// tau_min at the simulation's current state (restored afterwards); free_dofs
// the dofs no servo prescribes. +inf when they have no dynamics to speak of.
double FastestTimeConstant(Simulation& sim, const std::vector<int>& free_dofs);

// One stretch of a run with one step: from t_from [s] on.
struct TimestepSegment {
  double t_from = 0;
  TimestepChoice choice;
};

// "1.2e-04 s (n = 208, stroke)", and "a from 0 s, b from 0.5 s" for several.
std::string DescribeTimesteps(const std::vector<TimestepSegment>& segments);

}  // namespace finwing::run
