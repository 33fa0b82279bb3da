// The linear model (5.1) of the cycle-averaged coefficients in the reduced
// frequency, per angle of attack and Reynolds number:
//   C_L(alpha, k, Re) = C_L,k(alpha, Re) k + C_L,k0(alpha, Re)
//   C_D(alpha, k, Re) = C_D,k(alpha, Re) k + C_D,k0(alpha, Re)
// fitted by least squares over the tested frequencies, with 3-sigma
// intervals of slope and intercept (Fig. 5.8's error bars).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

namespace finwing::tunnel {

struct LineWithIntervals {
  int n = 0;
  double slope = 0, intercept = 0;
  // 3 standard errors of the estimates, from the residual variance with
  // n - 2 degrees of freedom (NaN for n < 3).
  double slope_3sigma = 0, intercept_3sigma = 0;
  double r2 = 0;
};

LineWithIntervals FitWithIntervals(const std::vector<double>& x,
                                   const std::vector<double>& y);

// One cycle-averaged test point.
struct TestPoint {
  double alpha_deg = 0, re = 0, k = 0, cl = 0, cd = 0;
};

struct Fit51 {
  double alpha_deg = 0, re = 0;
  double k_min = 0, k_max = 0;  // the tested range of k
  LineWithIntervals cl, cd;     // slope = C_.,k ; intercept = C_.,k0
};

// Groups the points by (alpha, Re) and fits each group (in alpha, then Re
// order).
std::vector<Fit51> FitModel51(const std::vector<TestPoint>& points);

nlohmann::json ToJson(const Fit51& fit);
// Reads a fit back from fits.json; throws ConfigError naming `where`.
Fit51 Fit51FromJson(const nlohmann::json& j, const std::string& where);

}  // namespace finwing::tunnel
