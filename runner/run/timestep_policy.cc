#include "runner/run/timestep_policy.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "plugins/config/config.h"
#include "plugins/config/number_text.h"

namespace finwing::run {
namespace {

// Beyond these the model has a mode no fixed explicit step should chase (or
// a force law with a jump that the differences see as one): the user
// decides.
constexpr double kMaxStepsPerPeriod = 1e6;
constexpr double kMinTimestep = 1e-7;  // [s]

// Least n with T / n <= bound (bound > 0); the tolerance keeps an exact
// quotient from rounding up.
double StepsFor(double period, double bound) {
  return std::ceil(period / bound - 1e-9);
}

struct Derivatives {
  Eigen::MatrixXd by_position, by_velocity;  // d qacc_free / d (q, qdot)_free
};

// Central differences of the forward pass's qacc over the free dofs; the
// state is restored (and forwarded) afterwards.
Derivatives ForwardDerivatives(Simulation& sim, const std::vector<int>& dofs) {
  const mjModel* m = sim.model();
  mjData* d = sim.data();
  const int k = static_cast<int>(dofs.size());
  const std::vector<mjtNum> qpos0(d->qpos, d->qpos + m->nq);
  const std::vector<mjtNum> qvel0(d->qvel, d->qvel + m->nv);
  std::vector<mjtNum> dq(m->nv, 0);
  // qacc of the free dofs with dof moved by dx in position or velocity.
  auto qacc_free = [&](int dof, double dx, bool position) {
    std::copy(qpos0.begin(), qpos0.end(), d->qpos);
    std::copy(qvel0.begin(), qvel0.end(), d->qvel);
    if (position) {
      dq[dof] = dx;
      mj_integratePos(m, d->qpos, dq.data(), 1);
      dq[dof] = 0;
    } else {
      d->qvel[dof] += dx;
    }
    sim.Forward(false);
    Eigen::VectorXd a(k);
    for (int i = 0; i < k; ++i) a[i] = d->qacc[dofs[i]];
    return a;
  };
  Derivatives out{Eigen::MatrixXd(k, k), Eigen::MatrixXd(k, k)};
  for (int j = 0; j < k; ++j) {
    const int dof = dofs[j];
    const double hv = 1e-6 * std::max(1.0, std::fabs(qvel0[dof]));
    const double hq = 1e-6;
    out.by_velocity.col(j) =
        (qacc_free(dof, hv, false) - qacc_free(dof, -hv, false)) / (2 * hv);
    out.by_position.col(j) =
        (qacc_free(dof, hq, true) - qacc_free(dof, -hq, true)) / (2 * hq);
  }
  std::copy(qpos0.begin(), qpos0.end(), d->qpos);
  std::copy(qvel0.begin(), qvel0.end(), d->qvel);
  sim.Forward(false);
  return out;
}

}  // namespace

const char* TimestepRuleName(TimestepRule rule) {
  switch (rule) {
    case TimestepRule::kOverride:
      return "--timestep";
    case TimestepRule::kPeriod:
      return "steps per period";
    case TimestepRule::kUpperBound:
      return "upper bound";
    case TimestepRule::kStroke:
      return "stroke step";
    case TimestepRule::kTimeConstant:
      return "time constant";
  }
  return "";
}

TimestepChoice ChooseTimestep(double period, double max_path_rate,
                              double time_constant, double model_timestep,
                              const TimestepPolicy& policy) {
  const double max_timestep =
      policy.max_timestep > 0 ? policy.max_timestep : model_timestep;
  TimestepChoice c;
  c.time_constant = time_constant;
  const double by_tau = policy.time_constant_fraction * time_constant;
  if (!(period > 0)) {
    c.timestep = std::min(max_timestep, by_tau);
    if (!(c.timestep >= kMinTimestep)) {
      throw ConfigError(
          "the time-step policy asks for a step of " +
          FormatNumber(c.timestep) + " s (fastest time constant " +
          FormatNumber(time_constant) + " s), below " +
          FormatNumber(kMinTimestep) + " s; give a fixed --timestep");
    }
    c.rule = by_tau < max_timestep ? TimestepRule::kTimeConstant
                                   : TimestepRule::kUpperBound;
    c.timestep /= policy.divisor;
    return c;
  }
  struct Bound {
    double n;
    TimestepRule rule;
  };
  const Bound bounds[] = {
      {static_cast<double>(policy.min_steps_per_period), TimestepRule::kPeriod},
      {StepsFor(period, max_timestep), TimestepRule::kUpperBound},
      {StepsFor(period * max_path_rate, policy.max_stroke_step),
       TimestepRule::kStroke},
      {std::isfinite(by_tau) ? StepsFor(period, by_tau) : 0.0,
       TimestepRule::kTimeConstant},
  };
  Bound tightest = bounds[0];
  for (const Bound& b : bounds) {
    if (b.n > tightest.n) tightest = b;
  }
  if (!(tightest.n <= kMaxStepsPerPeriod)) {
    throw ConfigError("the time-step policy asks for " +
                      FormatNumber(tightest.n) + " steps a period of " +
                      FormatNumber(period) +
                      " s (rule: " + TimestepRuleName(tightest.rule) +
                      ", fastest time constant " + FormatNumber(time_constant) +
                      " s), more than " + FormatNumber(kMaxStepsPerPeriod) +
                      "; give a fixed --timestep");
  }
  c.steps_per_period = static_cast<long>(tightest.n) * policy.divisor;
  c.rule = tightest.rule;
  c.timestep = period / static_cast<double>(c.steps_per_period);
  return c;
}

std::vector<int> FreeDofs(const mjModel* m,
                          const std::vector<int>& prescribed) {
  std::vector<int> free;
  for (int dof = 0; dof < m->nv; ++dof) {
    if (std::find(prescribed.begin(), prescribed.end(), dof) ==
        prescribed.end()) {
      free.push_back(dof);
    }
  }
  return free;
}

double FastestTimeConstant(Simulation& sim, const std::vector<int>& free_dofs) {
  if (free_dofs.empty()) return std::numeric_limits<double>::infinity();
  const Derivatives g = ForwardDerivatives(sim, free_dofs);
  const int k = static_cast<int>(free_dofs.size());
  // First-order form d/dt (q, qdot) = [[0, I], [A_q, A_qdot]] (q, qdot).
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(2 * k, 2 * k);
  jacobian.topRightCorner(k, k).setIdentity();
  jacobian.bottomLeftCorner(k, k) = g.by_position;
  jacobian.bottomRightCorner(k, k) = g.by_velocity;
  if (!jacobian.allFinite()) return std::numeric_limits<double>::infinity();
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(jacobian, false);
  const double rate = solver.eigenvalues().cwiseAbs().maxCoeff();
  return rate > 0 ? 1 / rate : std::numeric_limits<double>::infinity();
}

std::string DescribeTimesteps(const std::vector<TimestepSegment>& segments) {
  std::ostringstream os;
  os.precision(3);
  for (size_t i = 0; i < segments.size(); ++i) {
    const TimestepChoice& c = segments[i].choice;
    if (i > 0) os << ", then ";
    os << c.timestep << " s (";
    if (c.steps_per_period > 0) os << c.steps_per_period << " a period, ";
    os << TimestepRuleName(c.rule) << ")";
    if (segments.size() > 1) os << " from t = " << segments[i].t_from << " s";
  }
  return os.str();
}

}  // namespace finwing::run
