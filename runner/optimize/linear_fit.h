// Least-squares straight lines y = m x + b with R^2, for the linear gait
// laws (4.10): phi_f,1,0(v) = m_phi v + b_phi and Omega(v) = m_Omega v +
// b_Omega.
#pragma once

#include <vector>

namespace finwing::optimize {

struct LineFit {
  int n = 0;
  double slope = 0, intercept = 0;
  double r2 = 0;  // 1 - SS_res / SS_tot (1 for an exact fit, NaN if n < 2)
};

LineFit FitLine(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace finwing::optimize
