#include "runner/averaging/symmetric_product.h"

#include <cmath>
#include <stdexcept>

namespace finwing::averaging {
namespace {

// Dg_i(q) d for all inputs i at once: central differences along d / |d|
// with steps h and h/2, then Richardson. Returns the extrapolated columns;
// `error` gets |extrapolated - fine| per column.
Eigen::MatrixXd DirectionalDerivative(const MechanicalSystem& system,
                                      const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& d, double h,
                                      Eigen::MatrixXd& error) {
  const double norm = d.norm();
  const int n = system.dof(), m = system.inputs();
  if (norm == 0) {
    error = Eigen::MatrixXd::Zero(n, m);
    return Eigen::MatrixXd::Zero(n, m);
  }
  const Eigen::VectorXd u = d / norm;
  auto central = [&](double s) {
    return Eigen::MatrixXd((InputVectorFields(system, q + s * u) -
                            InputVectorFields(system, q - s * u)) /
                           (2 * s));
  };
  const Eigen::MatrixXd coarse = central(h), fine = central(h / 2);
  const Eigen::MatrixXd extrapolated = (4 * fine - coarse) / 3;
  error = norm * (extrapolated - fine).cwiseAbs();
  return norm * extrapolated;
}

}  // namespace

Eigen::MatrixXd InputVectorFields(const MechanicalSystem& system,
                                  const Eigen::VectorXd& q) {
  const int n = system.dof(), m = system.inputs();
  Eigen::MatrixXd f(n, m);
  for (int i = 0; i < m; ++i) f.col(i) = system.InputForce(i, q);
  return system.MassMatrix(q).ldlt().solve(f);
}

Eigen::VectorXd Christoffel(const MechanicalSystem& system,
                            const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                            const Eigen::VectorXd& w) {
  const Eigen::VectorXd cs = 0.25 * (system.QuadraticForce(q, v + w) -
                                     system.QuadraticForce(q, v - w));
  return system.MassMatrix(q).ldlt().solve(cs);
}

SymmetricProducts ComputeSymmetricProducts(const MechanicalSystem& system,
                                           const Eigen::VectorXd& q,
                                           const FiniteDifference& fd) {
  const int n = system.dof(), m = system.inputs();
  if (q.size() != n) {
    throw std::invalid_argument("the configuration has " +
                                std::to_string(q.size()) + " entries, not " +
                                std::to_string(n));
  }
  if (!(fd.step > 0)) {
    throw std::invalid_argument("the finite-difference step must be > 0");
  }
  SymmetricProducts s;
  s.inputs = m;
  s.step = fd.step;
  s.g = InputVectorFields(system, q);
  // dg[j].col(i) = Dg_i g_j.
  std::vector<Eigen::MatrixXd> dg(m), dg_err(m);
  for (int j = 0; j < m; ++j) {
    dg[j] = DirectionalDerivative(system, q, s.g.col(j), fd.step, dg_err[j]);
  }
  s.product.resize(PairCount(m));
  s.error.resize(PairCount(m));
  for (int i = 0; i < m; ++i) {
    for (int j = i; j < m; ++j) {
      const int p = PairIndex(i, j, m);
      s.product[p] = dg[j].col(i) + dg[i].col(j) +
                     2 * Christoffel(system, q, s.g.col(i), s.g.col(j));
      s.error[p] = dg_err[j].col(i) + dg_err[i].col(j);
    }
  }
  return s;
}

Eigen::VectorXd AveragedAcceleration(const MechanicalSystem& system,
                                     const Eigen::MatrixXd& mu,
                                     const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& qd,
                                     const FiniteDifference& fd) {
  const int m = system.inputs();
  if (mu.rows() != m || mu.cols() != m) {
    throw std::invalid_argument("mu must be " + std::to_string(m) + " x " +
                                std::to_string(m));
  }
  const SymmetricProducts s = ComputeSymmetricProducts(system, q, fd);
  Eigen::VectorXd a = system.DriftAcceleration(q, qd);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) a -= mu(i, j) * s.At(i, j);
  }
  return a;
}

EquilibriumConditions EquilibriumConditionsAt(const MechanicalSystem& system,
                                              const Eigen::VectorXd& q,
                                              const Eigen::VectorXd& qd,
                                              const FiniteDifference& fd) {
  const int n = system.dof(), m = system.inputs();
  EquilibriumConditions e;
  e.products = ComputeSymmetricProducts(system, q, fd);
  e.drift = system.DriftAcceleration(q, qd);
  e.conditions.inputs = m;
  e.conditions.coef.resize(n, PairCount(m));
  e.conditions.rhs = e.drift;
  for (int i = 0; i < m; ++i) {
    for (int j = i; j < m; ++j) {
      const int p = PairIndex(i, j, m);
      // mu_ij = mu_ji: an off-diagonal pair appears twice in sum_{i,j}.
      e.conditions.coef.col(p) = (i == j ? 1.0 : 2.0) * e.products.product[p];
    }
  }
  return e;
}

AveragedTrajectory IntegrateAveraged(const MechanicalSystem& system,
                                     const Eigen::MatrixXd& mu,
                                     const Eigen::VectorXd& kappa,
                                     const Eigen::VectorXd& q0,
                                     const Eigen::VectorXd& qd0,
                                     double duration, double dt, double sample,
                                     const FiniteDifference& fd) {
  if (!(dt > 0) || !(duration >= 0) || !(sample > 0)) {
    throw std::invalid_argument(
        "the averaged integration needs dt > 0, duration >= 0, sample > 0");
  }
  AveragedTrajectory out;
  Eigen::VectorXd q = q0;
  Eigen::VectorXd qd = qd0 + InputVectorFields(system, q0) * kappa;
  auto accel = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& v) {
    return AveragedAcceleration(system, mu, x, v, fd);
  };
  const long steps = std::lround(std::ceil(duration / dt - 1e-9));
  const double h = steps > 0 ? duration / steps : 0;
  double next = 0;
  for (long k = 0; k <= steps; ++k) {
    const double t = k * h;
    if (t >= next - 1e-12 || k == steps) {
      out.t.push_back(t);
      out.q.push_back(q);
      out.qd.push_back(qd);
      next += sample;
    }
    if (k == steps) break;
    const Eigen::VectorXd a1 = accel(q, qd);
    const Eigen::VectorXd v2 = qd + 0.5 * h * a1;
    const Eigen::VectorXd a2 = accel(q + 0.5 * h * qd, v2);
    const Eigen::VectorXd v3 = qd + 0.5 * h * a2;
    const Eigen::VectorXd a3 = accel(q + 0.5 * h * v2, v3);
    const Eigen::VectorXd v4 = qd + h * a3;
    const Eigen::VectorXd a4 = accel(q + h * v3, v4);
    q += h / 6 * (qd + 2 * v2 + 2 * v3 + v4);
    qd += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
  }
  return out;
}

Eigen::MatrixXd AveragedJacobian(const MechanicalSystem& system,
                                 const Eigen::MatrixXd& mu,
                                 const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& qd, double h,
                                 const FiniteDifference& fd) {
  const int n = system.dof();
  Eigen::MatrixXd jac(2 * n, 2 * n);
  for (int k = 0; k < 2 * n; ++k) {
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(n),
                    dv = Eigen::VectorXd::Zero(n);
    (k < n ? dq[k] : dv[k - n]) = h;
    const Eigen::VectorXd ap =
        AveragedAcceleration(system, mu, q + dq, qd + dv, fd);
    const Eigen::VectorXd am =
        AveragedAcceleration(system, mu, q - dq, qd - dv, fd);
    // d(qd)/dx: the identity on the velocity block.
    jac.col(k).head(n).setZero();
    if (k >= n) jac(k - n, k) = 1;
    jac.col(k).tail(n) = (ap - am) / (2 * h);
  }
  return jac;
}

}  // namespace finwing::averaging
