// Downwash induced by the bound vortex of an upstream foil (Sec. 3.2.3.4).
// Pure functions: no MuJoCo types.
#pragma once

#include <Eigen/Dense>
#include <limits>

namespace finwing::laws {

using Vec3 = Eigen::Vector3d;

// The dissertation writes two strengths (docs/physics.md):
enum class DownwashForm {
  // (3.19) + (3.20): w = C_G (r x Gamma) / (2 pi |r|^2) cos(atan(2|r|/b)),
  // i.e. C_G C_L l / (4 pi |r|^2) ... . Consistent with Kutta-Joukowski
  // (3.17) and Biot-Savart. The default.
  kKuttaBiotSavart,
  // (3.31) / (3.12): C_G C_L l / (2 pi |r|^2) ..., twice the above.
  kEquation331,
};

constexpr double kInfiniteSpan = std::numeric_limits<double>::infinity();

// Finite-filament factor cos(atan(2|r| / b)) = b / sqrt(b^2 + 4 |r|^2) of
// (3.20); 1 for an infinite span (the 2-D limit (3.21)).
double FiniteSpanFactor(double distance, double vortex_span);

// Velocity induced at a point by the bound vortex Gamma of an upstream foil
// (3.20)/(3.31). r points from the upstream foil's quarter-chord point to the
// point of interest. c_gamma = C_Gamma (0 turns the downwash off). Returns 0
// when |r| is below 1e-12 m (the vortex core; never reached by a chain of
// distinct links).
Vec3 InducedVelocity(const Vec3& r, const Vec3& gamma, double c_gamma,
                     double vortex_span, DownwashForm form);

}  // namespace finwing::laws
