// --refine: polishes a grid optimum with a local constrained optimizer
// (NLopt COBYLA) that runs new simulations: minimise J = J_E + gamma k1 J_SL
// (4.9) over (amp_deg, omega_hz) subject to speed(amp, omega) = v, from the
// grid optimum, within +-3 grid cells and the grid's range.
#pragma once

#include "runner/optimize/gait_oracle.h"

namespace finwing::optimize {

struct RefineRequest {
  double speed_bl = 0, gamma = 0, k1 = 0;
  double amp_deg = 0, omega_hz = 0;     // the grid optimum
  double cell_amp = 1, cell_omega = 1;  // grid spacings
  double amp_lo = 0, amp_hi = 0, omega_lo = 0, omega_hi = 0;  // grid range
  int max_evaluations = 60;
};

struct RefineResult {
  bool converged = false;
  double amp_deg = 0, omega_hz = 0, cost = 0, cost_energy = 0,
         stroke_length = 0, speed_bl = 0, mean_speed = 0;
  int simulations = 0;
  std::string message;
};

RefineResult RefineOptimum(GaitOracle& oracle, const RefineRequest& request);

}  // namespace finwing::optimize
