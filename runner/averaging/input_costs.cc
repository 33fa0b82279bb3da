#include "runner/averaging/input_costs.h"

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>

#include "runner/averaging/period_quadrature.h"

namespace finwing::averaging {
namespace {

double Accel(const gait::Waveform& v, double t) { return v.At(t).accel; }

}  // namespace

std::string CostName(Cost cost) {
  switch (cost) {
    case Cost::kAmplitude:
      return "amplitude";
    case Cost::kEnergy:
      return "energy";
    case Cost::kImpulse:
      return "impulse";
  }
  return "";
}

std::optional<Cost> ParseCost(const std::string& name) {
  for (Cost c : {Cost::kAmplitude, Cost::kEnergy, Cost::kImpulse}) {
    if (CostName(c) == name) return c;
  }
  return std::nullopt;
}

double Amplitude(const gait::Waveform& v) {
  return gait::HalfRange(v, gait::PathComponent::kAccel);
}

double MeanSquare(const gait::Waveform& v) {
  const double T = v.Period();
  const double a = Amplitude(v);
  const Integral i = IntegratePeriod(
      [&v](double t) {
        const double x = Accel(v, t);
        return x * x;
      },
      T, v.Breakpoints(), 1e-14, a * a * T);
  return i.value / T;
}

std::vector<double> SignChanges(const gait::Waveform& v, int samples) {
  const double T = v.Period();
  std::vector<double> grid;
  for (int i = 0; i <= samples; ++i) grid.push_back(T * i / samples);
  // A breakpoint is a possible jump through zero (a square wave): it is a
  // sample and a piece boundary.
  const auto breaks = v.Breakpoints();
  grid.insert(grid.end(), breaks.begin(), breaks.end());
  std::sort(grid.begin(), grid.end());
  std::vector<double> roots = breaks;
  auto f = [&v](double t) { return Accel(v, t); };
  std::vector<double> values(grid.size());
  for (size_t i = 0; i < grid.size(); ++i) {
    values[i] = f(grid[i]);
    if (values[i] == 0) roots.push_back(grid[i]);  // a zero on the grid
  }
  for (size_t i = 0; i + 1 < grid.size(); ++i) {
    const double a = grid[i], b = grid[i + 1], fa = values[i],
                 fb = values[i + 1];
    if (!(b > a) || fa == 0 || fb == 0 || (fa < 0) == (fb < 0)) continue;
    // A bracket across a jump (at a breakpoint, already a root) converges to
    // the jump: a duplicate that the quadratures merge.
    boost::uintmax_t iterations = 200;
    const auto r = boost::math::tools::toms748_solve(
        f, a, b, fa, fb,
        [T](double x, double y) { return std::fabs(x - y) <= 1e-15 * T; },
        iterations);
    roots.push_back(0.5 * (r.first + r.second));
  }
  return roots;
}

double Impulse(const gait::Waveform& v) {
  const double T = v.Period();
  const double a = Amplitude(v);
  const Integral i =
      IntegratePeriod([&v](double t) { return std::fabs(Accel(v, t)); }, T,
                      SignChanges(v), 1e-13, a * T);
  return i.value;
}

double CostValue(Cost cost, const std::vector<const gait::Waveform*>& inputs) {
  double sum = 0;
  for (const auto* v : inputs) {
    switch (cost) {
      case Cost::kAmplitude:
        sum += Amplitude(*v);
        break;
      case Cost::kEnergy:
        sum += MeanSquare(*v);
        break;
      case Cost::kImpulse:
        sum += Impulse(*v);
        break;
    }
  }
  return sum;
}

}  // namespace finwing::averaging
