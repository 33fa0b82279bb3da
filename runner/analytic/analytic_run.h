// A run of the analytic model: the shape follows the gait exactly (3.63)-
// (3.65), the group coordinates follow (3.59), integrated with the adaptive
// Dormand-Prince 5(4) pair (Boost.Odeint runge_kutta_dopri5 with dense
// output; MATLAB's ode45 of App. D.2).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "plugins/gait/gait.h"
#include "runner/analytic/dynamics.h"

namespace finwing::analytic {

struct AnalyticSettings {
  double duration = 30;  // [s] (App. D.2)
  // [s] mean speed over t >= this (App. D.2), in whole gait periods
  // (gait::WholePeriods).
  double average_from = 10;
  double initial_speed = 0.3;  // forward speed at t = 0 along x [m/s]
  double rtol = 1e-9;          // relative error tolerance per step [-]
  double atol = 1e-10;         // absolute error tolerance per step [SI]
  // States are recorded at these times (increasing, within [0, duration]).
  std::vector<double> sample_times;
  // Called at every observation time [s]; it may throw to stop the run (a
  // signal, assets/interrupt.h).
  std::function<void(double t)> on_observe;
};

struct AnalyticSample {
  double t = 0;
  VecX q;  // (x, y, theta_b, phi_1..phi_2L)
  VecX qdot;
  VecX torques;           // joint torques u~ (3.55) [N m]
  double joint_work = 0;  // int_0^t u~ . sdot dt [J]
};

struct AnalyticResult {
  // Over the whole periods of [average_from, duration], from the integrals
  // at the window's ends.
  gait::TimeWindow window;
  double mean_speed = 0;  // mean nose speed [m/s]
  double turn_rate = 0;   // mean theta_b rate [rad/s]
  double distance = 0;    // nose path length over [0, duration] [m]
  std::vector<AnalyticSample> samples;
  long rhs_evaluations = 0;
  long steps = 0;  // accepted adaptive steps
  double wall_seconds = 0;
};

// Group state (x, y, theta_b, xdot, ydot, theta_bdot), the joint work and the
// distance swum int_0^t |v_nose| dt: the mean speed is an integral the
// adaptive step controls, not a sum on some other model's time grid.
using GroupState = std::array<double, 8>;

class AnalyticFish {
 public:
  // `dynamics` must outlive this object; the gait is copied (its waveforms).
  // Throws std::invalid_argument when the gait does not have 2L coordinates.
  AnalyticFish(const FishDynamics& dynamics, const gait::Gait& gait);

  // Shape path (the gait's coordinates phi_1..phi_2L) at time t.
  void Shape(double t, VecX* s, VecX* sdot, VecX* sddot) const;
  // Generalized coordinates and velocities from a group state at time t.
  void Full(const GroupState& x, double t, VecX* q, VecX* qdot) const;
  // d/dt of the group state; `torques` (optional) receives u~.
  void Rate(const GroupState& x, double t, GroupState* dxdt,
            VecX* torques = nullptr) const;

  AnalyticResult Run(const AnalyticSettings& settings) const;

 private:
  const FishDynamics& dynamics_;
  std::vector<std::unique_ptr<gait::Waveform>> waveforms_;
  double period_ = 0;  // of the gait [s]
};

}  // namespace finwing::analytic
