// The fin on a cart of Sec. 3.2.3.5 (Fig. 3.11-3.12) averaged directly
// (Sec. 1.2.1): a cart of mass m on a rail along x carries a fin whose heave
// y(tau) and pitch theta(tau) are prescribed T-periodic paths; the fin is
// massless in effect, so
//   m xdd = f_x(xd, ydot(t), theta(t)),
// f the quasi-steady lift and drag (3.15)-(3.16) at the quarter chord in
// the relative flow v_inf - (xd, ydot, 0), b1 = (cos theta, sin theta, 0).
// The averaged dynamics are
//   m xbar_dd = F(xbar_d) = (1/T) int_0^T f_x(xbar_d, ydot(tau), theta(tau)),
// the mean force at a cart speed, by quadrature over one period.
// Pure functions: no MuJoCo types.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "plugins/gait/waveform.h"
#include "plugins/laws/foil_laws.h"

namespace finwing::averaging {

struct CartFin {
  laws::FoilSection section;
  Eigen::Vector3d v_inf = Eigen::Vector3d::Zero();
  double mass = 0;  // m [kg]
};

// f_x at cart speed u with the fin at (ydot, theta).
double CartFinForce(const CartFin& c, double u, double ydot, double theta);

// F(u): the period mean of f_x. The drag term |v_rel x b1| has a kink
// wherever the relative flow lines up with the chord, at times that depend
// on u; each evaluation finds them (sign changes of (v_rel x b1)_z on a grid
// of the period, refined by bisection) and integrates the smooth pieces by
// composite 20-point Gauss rules (8 panels per piece).
class AveragedCartForce {
 public:
  AveragedCartForce(const CartFin& c, const gait::Waveform& heave,
                    const gait::Waveform& pitch);
  double operator()(double u) const;
  double period() const { return period_; }

 private:
  // (v_rel x b1)_z at cart speed u and time tau.
  double Cross(double u, double tau) const;
  CartFin c_;
  std::unique_ptr<gait::Waveform> heave_, pitch_;
  double period_ = 0;
  std::vector<double> breaks_;               // the paths' own breakpoints
  std::vector<double> grid_, ydot_, theta_;  // samples for the sign search
};

struct CartTrajectory {
  std::vector<double> t, x, v;
};

// m xbar_dd = F(xbar_d) from (x0, v0) by classical RK4 with step dt, sampled
// every `sample` (rounded to whole steps) and at the end.
CartTrajectory IntegrateAveragedCart(const AveragedCartForce& force,
                                     double mass, double x0, double v0,
                                     double duration, double dt, double sample);

// The speed where F = 0 between lo and hi (F(lo), F(hi) of opposite signs),
// by bisection to 1e-13; NaN when not bracketed.
double TerminalSpeed(const AveragedCartForce& force, double lo, double hi);

}  // namespace finwing::averaging
