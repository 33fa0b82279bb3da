// The fin on a cart (Sec. 3.2.3.5) run in MuJoCo with the gait servo and the
// foil plugin, against the averaged dynamics of cart_fin.h built from the
// same model: the cart mass from MuJoCo's mass matrix, the foil section and
// the free stream from the plugins, the paths from the servo.
#pragma once

#include <string>
#include <vector>

#include "plugins/host/simulation.h"
#include "runner/averaging/cart_fin.h"
#include "runner/averaging/run_record.h"

namespace finwing::averaging {

struct CartFinSettings {
  std::string cart = "x";       // slide along the rail
  std::string heave = "y";      // prescribed slide
  std::string pitch = "theta";  // prescribed hinge at the quarter chord
  double duration = 300;        // [s]
  double max_step = 0.002;      // [s]; the step divides the period
  double sample = 0.05;         // [s], rounded to whole steps
  int averaged_steps_per_period = 200;
};

struct CartFinResult {
  CartFin cart;
  double period = 0;          // T of the paths [s]
  double coupling = 0;        // max |M_x,j| / M_xx over the other dofs
  double static_force = 0;    // F(0) [N]
  double terminal_speed = 0;  // F(U) = 0 [m/s], NaN if none in +-100 m/s
  // m / |dF/du| at U: the time scale on which the speed settles [s].
  double relaxation_time = 0;
  RunRecord actual;  // q = (x, ...) samples and period means
  CartTrajectory averaged;
  // Period means of the cart speed, actual and averaged, on the same
  // periods [k T, (k + 1) T] (from the displacements over each period).
  std::vector<double> period_start, mean_speed_actual, mean_speed_averaged;
};

// Starts the servo's joints on their paths at t = 0 with the cart at rest at
// x = 0 (the same initial conditions for both), runs `settings.duration`.
// Throws ConfigError for a model without exactly one gait servo and one foil
// or without the named joints.
CartFinResult RunCartFin(Simulation& sim, const CartFinSettings& settings);

}  // namespace finwing::averaging
