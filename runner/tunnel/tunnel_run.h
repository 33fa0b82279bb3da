// One wind-tunnel test point (Sec. 5.2): the model on its sting at angle of
// attack alpha in the free stream of Reynolds number Re, flapping at f. The
// balance's force is averaged over whole periods after a transient and
// reduced to coefficients on the wings' planform area S and the free-stream
// dynamic pressure q = rho U^2 / 2:
//   C_L = lift / (q S), lift normal to the stream (up);
//   C_D = drag / (q S), drag along the stream (downstream; < 0 is thrust);
//   k = pi f c / U, the reduced frequency.
#pragma once

#include <string>

#include "runner/tunnel/tunnel_model.h"

namespace finwing::tunnel {

// Their ranges are declared with the tunnel's keys (tunnel_sweep.h).
struct TunnelSettings {
  int settle_periods = 2;  // discarded: the twist's transient
  int periods = 3;         // averaged; their spread is reported
  // Steps per flapping period at least: the time-step policy's minimum
  // (runner/run/timestep_policy.h; dt = T / N also keeps dt <= the model's
  // timestep, so that N samples of the balance tile each period exactly).
  int min_steps = 200;
  // f = 0 has no period: the same number of windows of this length [s].
  double hold_period = 0.05;
};

struct TunnelResult {
  double u = 0;           // U [m/s]
  double k = 0;           // pi f c / U
  double cl = 0, cd = 0;  // cycle-averaged coefficients
  // Spread over periods: the sample standard deviation of the period means
  // (0 in an exactly periodic state).
  double cl_spread = 0, cd_spread = 0;
  double lift = 0, drag = 0;  // [N]
  double cm = 0;              // pitching moment about the mount, nose up, / qSc
  double power = 0;           // mean flapping power of the servo [W]
  // Twist of the left wing's outermost blade element (nose up) [deg]: mean
  // and half peak-to-peak over the averaged periods; NaN for rigid wings.
  double twist_mean_deg = 0, twist_amp_deg = 0;
  double dt = 0;  // [s] (runner/run/timestep_policy.h)
  long steps = 0;
  std::string warning;  // a MuJoCo warning, if any
};

// Throws SimulationError if the run diverges.
TunnelResult RunTunnelPoint(const TunnelModel& model, double alpha_rad,
                            double re, double freq_hz,
                            const TunnelSettings& settings);

}  // namespace finwing::tunnel
