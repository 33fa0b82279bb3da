#include "runner/averaging/period_quadrature.h"

#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <stdexcept>

namespace finwing::averaging {

GaussRule GaussOn(double a, double b) {
  using Rule = boost::math::quadrature::gauss<double, kGaussNodes>;
  const auto& xs = Rule::abscissa();  // the non-negative half
  const auto& ws = Rule::weights();
  GaussRule r;
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  int k = 0;
  for (size_t i = 0; i < xs.size(); ++i) {
    r.x[k] = mid - half * xs[i];
    r.w[k++] = half * ws[i];
    r.x[k] = mid + half * xs[i];
    r.w[k++] = half * ws[i];
  }
  return r;
}

std::vector<double> PanelEdges(double period, const std::vector<double>& breaks,
                               int per_piece) {
  std::vector<double> cuts = {0.0, period};
  for (double t : breaks) {
    t = std::fmod(t, period);
    if (t < 0) t += period;
    cuts.push_back(t);
  }
  std::sort(cuts.begin(), cuts.end());
  // Breakpoints closer than this are one (a panel of zero width adds nothing).
  const double eps = 1e-14 * period;
  std::vector<double> pieces = {cuts[0]};
  for (double t : cuts) {
    if (t - pieces.back() > eps) pieces.push_back(t);
  }
  pieces.back() = period;
  std::vector<double> edges = {0.0};
  for (size_t p = 0; p + 1 < pieces.size(); ++p) {
    const double a = pieces[p], b = pieces[p + 1];
    for (int k = 1; k <= per_piece; ++k) {
      edges.push_back(k == per_piece ? b : a + (b - a) * k / per_piece);
    }
  }
  return edges;
}

double CommonPeriod(const std::vector<const gait::Waveform*>& inputs) {
  if (inputs.empty()) throw std::invalid_argument("no input waveforms");
  const double T = inputs[0]->Period();
  for (const auto* w : inputs) {
    if (std::fabs(w->Period() - T) > 1e-12 * T) {
      throw std::invalid_argument(
          "the input waveforms have different periods (" + std::to_string(T) +
          " and " + std::to_string(w->Period()) +
          " s); the shape parameters "
          "of Definition 1.7 need one common period T");
    }
  }
  return T;
}

std::vector<double> AllBreakpoints(
    const std::vector<const gait::Waveform*>& inputs) {
  std::vector<double> out;
  for (const auto* w : inputs) {
    const auto b = w->Breakpoints();
    out.insert(out.end(), b.begin(), b.end());
  }
  return out;
}

Integral IntegratePeriod(const std::function<double(double)>& f, double period,
                         const std::vector<double>& breaks, double rel_tol,
                         double scale) {
  auto composite = [&](int per_piece) {
    const auto edges = PanelEdges(period, breaks, per_piece);
    double sum = 0;
    for (size_t p = 0; p + 1 < edges.size(); ++p) {
      const GaussRule r = GaussOn(edges[p], edges[p + 1]);
      for (int k = 0; k < kGaussNodes; ++k) sum += r.w[k] * f(r.x[k]);
    }
    return sum;
  };
  Integral out;
  int n = 2;
  double coarse = composite(1);
  while (true) {
    const double fine = composite(n);
    out = {fine, std::fabs(fine - coarse), n};
    if (out.error <= rel_tol * std::max(std::fabs(fine), scale) || n >= 4096) {
      return out;
    }
    coarse = fine;
    n *= 2;
  }
}

}  // namespace finwing::averaging
