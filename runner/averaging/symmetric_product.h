// The numerical symmetric product (Sec. 1.3's first contribution) and the
// averaged dynamics (1.10)/(1.11) of any MechanicalSystem.
//
// With Y_0 = (qd, f(q, qd)) and Y_i = (0, g_i(q)) the Lie brackets of
// Definition 1.5 give (Remark 1.6)
//   <Y_i : Y_j> = [Y_j, [Y_0, Y_i]] = (0, <g_i : g_j>),
//   <g_i : g_j> = Dg_i g_j + Dg_j g_i - d2f/dqd2 (g_i, g_j)
//              = nabla_{g_i} g_j + nabla_{g_j} g_i,
// the terms of f linear in qd (damping, velocity feedback) dropping out and
// the quadratic part f = -Gamma(qd, qd) giving the Levi-Civita connection of
// M: Gamma(v, w) = M^-1 c_s(v, w), c_s the polarisation of c,
// c_s(v, w) = (c(v + w) - c(v - w)) / 4, exact for a quadratic c.
// The directional derivatives Dg_i g_j are central differences along g_j
// with one Richardson extrapolation (error O(h^4)); the difference between
// the extrapolated and the finer central estimate is reported as the error
// estimate.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "runner/averaging/mechanical_system.h"
#include "runner/averaging/waveform_optimizer.h"

namespace finwing::averaging {

struct FiniteDifference {
  // h: the length of the step along g_j / |g_j| in q (rad or m). The
  // central steps are h and h/2.
  double step = 1e-3;
};

// g_i(q) = M(q)^-1 F_i(q), one column per input.
Eigen::MatrixXd InputVectorFields(const MechanicalSystem& system,
                                  const Eigen::VectorXd& q);

// Gamma(q; v, w) = M^-1 c_s(v, w).
Eigen::VectorXd Christoffel(const MechanicalSystem& system,
                            const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                            const Eigen::VectorXd& w);

struct SymmetricProducts {
  Eigen::MatrixXd g;  // n x m, the input vector fields at q
  // <g_i : g_j> and its error estimate for the pairs i <= j (PairIndex).
  std::vector<Eigen::VectorXd> product, error;
  double step = 0;
  int inputs = 0;
  const Eigen::VectorXd& At(int i, int j) const {
    return product[PairIndex(i, j, inputs)];
  }
};

SymmetricProducts ComputeSymmetricProducts(const MechanicalSystem& system,
                                           const Eigen::VectorXd& q,
                                           const FiniteDifference& fd = {});

// (1.11): the averaged acceleration
//   qdd = DriftAcceleration(q, qd) - sum_{i,j} mu_ij <g_i : g_j>(q).
Eigen::VectorXd AveragedAcceleration(const MechanicalSystem& system,
                                     const Eigen::MatrixXd& mu,
                                     const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& qd,
                                     const FiniteDifference& fd = {});

// The equilibrium conditions (2.18) at (q, qd): the position rows hold when
// qd = 0; the acceleration rows are, per coordinate k,
//   sum_i mu_ii <g_i:g_i>_k + sum_{i<j} mu_ij 2 <g_i:g_j>_k = a_k,
// a = DriftAcceleration(q, qd). One MuConditions row per coordinate.
struct EquilibriumConditions {
  MuConditions conditions;
  SymmetricProducts products;
  Eigen::VectorXd drift;  // a
};
EquilibriumConditions EquilibriumConditionsAt(const MechanicalSystem& system,
                                              const Eigen::VectorXd& q,
                                              const Eigen::VectorXd& qd,
                                              const FiniteDifference& fd = {});

// The averaged system (1.10) integrated by classical RK4 from
//   qbar(0) = q0, qbar_dot(0) = qd0 + sum_i kappa_i g_i(q0),
// sampled every `sample` seconds (and at the end).
struct AveragedTrajectory {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, qd;
};
AveragedTrajectory IntegrateAveraged(const MechanicalSystem& system,
                                     const Eigen::MatrixXd& mu,
                                     const Eigen::VectorXd& kappa,
                                     const Eigen::VectorXd& q0,
                                     const Eigen::VectorXd& qd0,
                                     double duration, double dt, double sample,
                                     const FiniteDifference& fd = {});

// The Jacobian of the averaged vector field x -> (qd, qdd) at (q, qd) by
// central differences (step h), 2n x 2n; its eigenvalues tell whether an
// equilibrium is hyperbolically stable (Theorem 1.8).
Eigen::MatrixXd AveragedJacobian(const MechanicalSystem& system,
                                 const Eigen::MatrixXd& mu,
                                 const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& qd, double h = 1e-5,
                                 const FiniteDifference& fd = {});

}  // namespace finwing::averaging
