// The study of `finwing cart-fin`: the fin on a cart of Sec. 3.2.3.5
// (Fig. 3.11-3.12), MuJoCo with the gait servo and the foil plugin against
// the directly averaged dynamics (cart_fin_run.h), and the period means of
// the cart speed compared once the speed has settled.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "runner/averaging/study_text.h"

namespace finwing::averaging {

struct CartFinStudySettings {
  std::string model;      // MJCF file; empty: the bundled cart_fin.xml
  std::string out;        // the output folder
  double duration = 100;  // simulated time [s]
  // phi_theta [deg] of theta = theta0 cos(W t + phi); NaN: the model's.
  double phase_deg = std::nan("");
  std::vector<std::string> gait;  // key=value gait keys for the servo
  double max_step = 0.002;  // largest time step [s]; it divides the period
  double sample = 0.05;     // time-series interval [s]
  // Period means are compared after this many relaxation times.
  int settle_periods = 10;
  bool plot = true;      // draw fig_cart_fin.png
  bool progress = true;  // a progress bar on stderr
};

// Runs the study, writes cart_fin.json, cart_fin_actual.csv,
// cart_fin_averaged.csv, cart_fin_periods.csv (and the figure) into
// settings.out and prints the summary; the folder is removed again if the
// study fails. Throws ConfigError for bad settings or a model that is not a
// fin on a cart.
void RunCartFinStudy(const CartFinStudySettings& settings,
                     const Printer& print);

}  // namespace finwing::averaging
