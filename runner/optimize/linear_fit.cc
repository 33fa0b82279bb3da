#include "runner/optimize/linear_fit.h"

#include <cmath>

namespace finwing::optimize {

LineFit FitLine(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit fit;
  fit.n = static_cast<int>(x.size());
  if (fit.n < 2) {
    fit.slope = fit.intercept = fit.r2 = std::nan("");
    return fit;
  }
  double mx = 0, my = 0;
  for (int i = 0; i < fit.n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= fit.n;
  my /= fit.n;
  double sxx = 0, sxy = 0, syy = 0;
  for (int i = 0; i < fit.n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx == 0) {
    fit.slope = fit.intercept = fit.r2 = std::nan("");
    return fit;
  }
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  double ss_res = 0;
  for (int i = 0; i < fit.n; ++i) {
    const double r = y[i] - (fit.slope * x[i] + fit.intercept);
    ss_res += r * r;
  }
  fit.r2 = syy > 0 ? 1 - ss_res / syy : 1.0;
  return fit;
}

}  // namespace finwing::optimize
