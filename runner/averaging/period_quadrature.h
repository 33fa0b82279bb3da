// Quadrature over one period of functions that are smooth between known
// breakpoints (the switching times of square waves, the zero crossings of
// |v|): composite 20-point Gauss-Legendre, panels doubled until two
// successive results agree. Pure functions, no MuJoCo types.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "plugins/gait/waveform.h"

namespace finwing::averaging {

// The 20-point Gauss-Legendre rule on [a, b].
inline constexpr int kGaussNodes = 20;
struct GaussRule {
  std::array<double, kGaussNodes> x{}, w{};
};
GaussRule GaussOn(double a, double b);

// [0, T] split at `breaks` (any order, reduced mod T, duplicates dropped)
// and each piece into `per_piece` equal panels: the panel ends in order.
std::vector<double> PanelEdges(double period, const std::vector<double>& breaks,
                               int per_piece);

// The common period of `inputs`; throws std::invalid_argument when the
// periods differ by more than 1e-12 relative or the list is empty.
double CommonPeriod(const std::vector<const gait::Waveform*>& inputs);

// The union of the inputs' breakpoints.
std::vector<double> AllBreakpoints(
    const std::vector<const gait::Waveform*>& inputs);

struct Integral {
  double value = 0;
  double error = 0;  // |I(2n panels) - I(n panels)|
  int panels_per_piece = 0;
};

// Integral of f over [0, T] by composite Gauss rules, doubling the panels of
// every piece from 2 until the estimate is below rel_tol * max(|I|, scale)
// (scale: a magnitude of the integrand times T below which errors do not
// matter) or 4096 panels per piece.
Integral IntegratePeriod(const std::function<double(double)>& f, double period,
                         const std::vector<double>& breaks, double rel_tol,
                         double scale);

}  // namespace finwing::averaging
