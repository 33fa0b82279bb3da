#include "runner/averaging/cart_fin.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "runner/averaging/period_quadrature.h"

namespace finwing::averaging {

double CartFinForce(const CartFin& c, double u, double ydot, double theta) {
  const Eigen::Vector3d v_qc(u, ydot, 0);
  const Eigen::Vector3d b1(std::cos(theta), std::sin(theta), 0);
  const laws::FoilForces f = laws::ComputeFoilForces(
      c.section, c.v_inf - v_qc, b1, Eigen::Vector3d::UnitZ());
  return f.lift.x() + f.drag.x();
}

AveragedCartForce::AveragedCartForce(const CartFin& c,
                                     const gait::Waveform& heave,
                                     const gait::Waveform& pitch)
    : c_(c), heave_(heave.Clone()), pitch_(pitch.Clone()) {
  period_ = CommonPeriod({&heave, &pitch});
  breaks_ = AllBreakpoints({&heave, &pitch});
  const int n = 512;
  for (int k = 0; k <= n; ++k) {
    const double t = period_ * k / n;
    grid_.push_back(t);
    ydot_.push_back(heave_->At(t).rate);
    theta_.push_back(pitch_->At(t).value);
  }
}

double AveragedCartForce::Cross(double u, double tau) const {
  const double ydot = heave_->At(tau).rate, th = pitch_->At(tau).value;
  const double vx = c_.v_inf.x() - u, vy = c_.v_inf.y() - ydot;
  return vx * std::sin(th) - vy * std::cos(th);
}

double AveragedCartForce::operator()(double u) const {
  std::vector<double> breaks = breaks_;
  const double vx = c_.v_inf.x() - u;
  double prev = 0;
  for (size_t k = 0; k < grid_.size(); ++k) {
    const double g = vx * std::sin(theta_[k]) -
                     (c_.v_inf.y() - ydot_[k]) * std::cos(theta_[k]);
    if (k > 0 && (g < 0) != (prev < 0)) {
      double a = grid_[k - 1], b = grid_[k], fa = prev;
      for (int i = 0; i < 60 && b - a > 1e-15 * period_; ++i) {
        const double mid = 0.5 * (a + b), fm = Cross(u, mid);
        if ((fm < 0) == (fa < 0)) {
          a = mid;
          fa = fm;
        } else {
          b = mid;
        }
      }
      breaks.push_back(0.5 * (a + b));
    }
    prev = g;
  }
  const auto edges = PanelEdges(period_, breaks, 8);
  double sum = 0;
  for (size_t p = 0; p + 1 < edges.size(); ++p) {
    const GaussRule r = GaussOn(edges[p], edges[p + 1]);
    for (int k = 0; k < kGaussNodes; ++k) {
      sum += r.w[k] * CartFinForce(c_, u, heave_->At(r.x[k]).rate,
                                   pitch_->At(r.x[k]).value);
    }
  }
  return sum / period_;
}

CartTrajectory IntegrateAveragedCart(const AveragedCartForce& force,
                                     double mass, double x0, double v0,
                                     double duration, double dt,
                                     double sample) {
  if (!(mass > 0) || !(dt > 0) || !(duration > 0) || !(sample > 0)) {
    throw std::invalid_argument(
        "the averaged cart needs mass, dt, duration, sample > 0");
  }
  CartTrajectory out;
  const long steps = std::lround(std::ceil(duration / dt - 1e-9));
  const double h = duration / steps;
  const long every = std::max(1L, std::lround(sample / h));
  double x = x0, v = v0;
  auto a = [&](double vel) { return force(vel) / mass; };
  for (long k = 0; k <= steps; ++k) {
    if (k % every == 0 || k == steps) {
      out.t.push_back(k * h);
      out.x.push_back(x);
      out.v.push_back(v);
    }
    if (k == steps) break;
    const double k1 = a(v), k2 = a(v + 0.5 * h * k1), k3 = a(v + 0.5 * h * k2),
                 k4 = a(v + h * k3);
    x += h / 6 *
         (v + 2 * (v + 0.5 * h * k1) + 2 * (v + 0.5 * h * k2) + (v + h * k3));
    v += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return out;
}

double TerminalSpeed(const AveragedCartForce& force, double lo, double hi) {
  double flo = force(lo), fhi = force(hi);
  if (flo == 0) return lo;
  if (fhi == 0) return hi;
  if ((flo < 0) == (fhi < 0)) return std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 200 && hi - lo > 1e-13 * (1 + std::fabs(lo)); ++i) {
    const double mid = 0.5 * (lo + hi), fm = force(mid);
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace finwing::averaging
