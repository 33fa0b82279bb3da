#include "plugins/gait/crank_rocker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <vector>

namespace finwing::gait {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

struct Pose {
  double q3 = 0, q4 = 0;  // coupler and rocker angles [rad]
};

// Position analysis: B from the triangle O4-A-B (law of cosines at O4), on
// the branch to the right of the ray O4 -> A.
Pose Solve(const CrankRockerLengths& l, double q2) {
  const double ax = l.crank * std::cos(q2), ay = l.crank * std::sin(q2);
  const double ex = ax - l.ground, ey = ay;  // A - O4
  const double s = std::hypot(ex, ey);
  const double cos_beta =
      (l.rocker * l.rocker + s * s - l.coupler * l.coupler) /
      (2 * l.rocker * s);
  const double beta = std::acos(std::clamp(cos_beta, -1.0, 1.0));
  Pose p;
  p.q4 = std::atan2(ey, ex) - beta;
  const double bx = l.ground + l.rocker * std::cos(p.q4);
  const double by = l.rocker * std::sin(p.q4);
  p.q3 = std::atan2(by - ay, bx - ax);
  return p;
}

// The rocker angle on the continuous branch through `reference`.
double Near(double angle, double reference) {
  return reference + std::remainder(angle - reference, kTwoPi);
}

// d q4 / d q2 vanishes where crank and coupler are collinear.
double Collinearity(const CrankRockerLengths& l, double q2) {
  return std::sin(q2 - Solve(l, q2).q3);
}

}  // namespace

std::string CrankRockerProblem(const CrankRockerLengths& l) {
  std::ostringstream os;
  const double a = l.crank, b = l.coupler, c = l.rocker, d = l.ground;
  if (!(a > 0 && b > 0 && c > 0 && d > 0) || !std::isfinite(a + b + c + d)) {
    os << "every length must be positive and finite (crank " << a
       << " m, coupler " << b << " m, rocker " << c << " m, ground " << d
       << " m)";
    return os.str();
  }
  if (!(d - a > std::fabs(b - c)) || !(d + a < b + c) ||
      !(a < std::min({b, c, d}))) {
    os << "crank " << a << " m, coupler " << b << " m, rocker " << c
       << " m, ground " << d
       << " m is not a crank-rocker: it needs the crank shortest, "
          "ground - crank > |coupler - rocker| and ground + crank < "
          "coupler + rocker (a transmission angle that never reaches 0 or "
          "180 deg)";
    return os.str();
  }
  return "";
}

RockerState RockerAt(const CrankRockerLengths& l, double q2, double w2) {
  const Pose p = Solve(l, q2);
  const double a = l.crank, b = l.coupler, c = l.rocker;
  // Velocity loop a w2 e^{i q2} + b w3 e^{i q3} = c w4 e^{i q4}, projected on
  // the normals of the coupler and of the rocker.
  const double s43 = std::sin(p.q4 - p.q3);
  const double w4 = a * w2 * std::sin(q2 - p.q3) / (c * s43);
  const double w3 = a * w2 * std::sin(q2 - p.q4) / (b * s43);
  // Acceleration loop (constant crank rate), projected on the coupler:
  // -a w2^2 cos(q2-q3) - b w3^2 + c a4 sin(q4-q3) + c w4^2 cos(q4-q3) = 0.
  const double a4 = (a * w2 * w2 * std::cos(q2 - p.q3) + b * w3 * w3 -
                     c * w4 * w4 * std::cos(p.q4 - p.q3)) /
                    (c * s43);
  return {p.q4, w4, a4};
}

RockerStroke FindStroke(const CrankRockerLengths& l) {
  // Bracket the two roots of the collinearity on a fine crank grid, then
  // bisect each to round-off.
  constexpr int kSamples = 720;
  const double reference = Solve(l, 0).q4;
  std::vector<double> roots;
  double q_prev = 0, f_prev = Collinearity(l, 0);
  for (int k = 1; k <= kSamples; ++k) {
    const double q = kTwoPi * k / kSamples;
    const double f = Collinearity(l, q);
    if ((f_prev < 0) != (f < 0)) {
      double lo = q_prev, hi = q, f_lo = f_prev;
      for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
        const double mid = 0.5 * (lo + hi);
        const double f_mid = Collinearity(l, mid);
        if ((f_mid < 0) == (f_lo < 0)) {
          lo = mid;
          f_lo = f_mid;
        } else {
          hi = mid;
        }
      }
      roots.push_back(0.5 * (lo + hi));
    }
    q_prev = q;
    f_prev = f;
  }
  RockerStroke s;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -s.min;
  for (double q2 : roots) {
    const double q4 = Near(Solve(l, q2).q4, reference);
    if (q4 < s.min) {
      s.min = q4;
      s.crank_at_min = q2;
    }
    if (q4 > s.max) {
      s.max = q4;
      s.crank_at_max = q2;
    }
  }
  const double up = std::fmod(s.crank_at_max - s.crank_at_min + kTwoPi, kTwoPi);
  s.time_ratio = up / (kTwoPi - up);
  return s;
}

CrankRockerWaveform::CrankRockerWaveform(const CrankRockerLengths& lengths,
                                         double mean, double omega,
                                         double phase)
    : l_(lengths), mean_(mean), omega_(omega), phase_(phase) {
  stroke_ = FindStroke(l_);
  mid_ = 0.5 * (stroke_.min + stroke_.max);
}

PathSample CrankRockerWaveform::At(double t) const {
  const double q2 = stroke_.crank_at_min + omega_ * t + phase_;
  const RockerState r = RockerAt(l_, q2, omega_);
  return {mean_ + Near(r.angle, mid_) - mid_, r.rate, r.accel};
}

double CrankRockerWaveform::Period() const { return kTwoPi / omega_; }

std::unique_ptr<Waveform> CrankRockerWaveform::Clone() const {
  return std::make_unique<CrankRockerWaveform>(*this);
}

}  // namespace finwing::gait
