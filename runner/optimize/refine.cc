#include "runner/optimize/refine.h"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

namespace finwing::optimize {
namespace {

struct Problem {
  GaitOracle* oracle = nullptr;
  const RefineRequest* r = nullptr;
  int evaluations = 0;
  GaitSample Sample(const std::vector<double>& u) {
    ++evaluations;
    return oracle->At(r->amp_deg + u[0] * r->cell_amp,
                      r->omega_hz + u[1] * r->cell_omega);
  }
};

double Objective(const std::vector<double>& u, std::vector<double>&,
                 void* data) {
  auto* p = static_cast<Problem*>(data);
  const GaitSample s = p->Sample(u);
  // J_E and J_SL depend on the gait only; a failed run still has them.
  const double j = s.cost_energy + p->r->gamma * p->r->k1 * s.stroke_length;
  return std::isfinite(j) ? j : 1e300;
}

// speed / v - 1 = 0
double SpeedConstraint(const std::vector<double>& u, std::vector<double>&,
                       void* data) {
  auto* p = static_cast<Problem*>(data);
  const GaitSample s = p->Sample(u);
  if (!s.ok || !std::isfinite(s.speed_bl)) return 1e3;
  return s.speed_bl / p->r->speed_bl - 1;
}

}  // namespace

RefineResult RefineOptimum(GaitOracle& oracle, const RefineRequest& r) {
  RefineResult out;
  const int before = oracle.simulations();
  Problem problem{&oracle, &r};
  nlopt::opt opt(nlopt::LN_COBYLA, 2);
  const double lo0 = std::max(-3.0, (r.amp_lo - r.amp_deg) / r.cell_amp);
  const double hi0 = std::min(3.0, (r.amp_hi - r.amp_deg) / r.cell_amp);
  const double lo1 = std::max(-3.0, (r.omega_lo - r.omega_hz) / r.cell_omega);
  const double hi1 = std::min(3.0, (r.omega_hi - r.omega_hz) / r.cell_omega);
  opt.set_lower_bounds({lo0, lo1});
  opt.set_upper_bounds({hi0, hi1});
  opt.set_min_objective(Objective, &problem);
  opt.add_equality_constraint(SpeedConstraint, &problem, 1e-4);
  opt.set_xtol_abs(1e-3);
  opt.set_maxeval(r.max_evaluations);
  opt.set_initial_step(0.25);
  std::vector<double> u{0.0, 0.0};
  try {
    double value = 0;
    const nlopt::result res = opt.optimize(u, value);
    out.converged = res > 0 && res != nlopt::MAXEVAL_REACHED;
    out.message = res == nlopt::MAXEVAL_REACHED ? "max evaluations" : "ok";
  } catch (const std::exception& e) {
    out.message = e.what();
  }
  out.amp_deg = r.amp_deg + u[0] * r.cell_amp;
  out.omega_hz = r.omega_hz + u[1] * r.cell_omega;
  const GaitSample s = oracle.At(out.amp_deg, out.omega_hz);
  out.cost_energy = s.cost_energy;
  out.stroke_length = s.stroke_length;
  out.cost = s.cost_energy + r.gamma * r.k1 * s.stroke_length;
  out.speed_bl = s.speed_bl;
  out.mean_speed = s.mean_speed;
  if (!s.ok || std::fabs(s.speed_bl / r.speed_bl - 1) > 1e-3) {
    out.converged = false;
    if (out.message == "ok") out.message = "speed constraint not met";
  }
  out.simulations = oracle.simulations() - before;
  return out;
}

}  // namespace finwing::optimize
