#include "plugins/laws/downwash.h"

#include <cmath>
#include <numbers>

namespace finwing::laws {

double FiniteSpanFactor(double distance, double vortex_span) {
  if (std::isinf(vortex_span)) return 1.0;
  return vortex_span /
         std::sqrt(vortex_span * vortex_span + 4.0 * distance * distance);
}

Vec3 InducedVelocity(const Vec3& r, const Vec3& gamma, double c_gamma,
                     double vortex_span, DownwashForm form) {
  const double r2 = r.squaredNorm();
  if (c_gamma == 0.0 || r2 < 1e-24) return Vec3::Zero();
  const double strength = form == DownwashForm::kEquation331 ? 2.0 : 1.0;
  // An infinite vortex needs no distance, and so no square root.
  const double factor = std::isinf(vortex_span)
                            ? 1.0
                            : FiniteSpanFactor(std::sqrt(r2), vortex_span);
  return (strength * c_gamma * factor / (2.0 * std::numbers::pi * r2)) *
         r.cross(gamma);
}

}  // namespace finwing::laws
