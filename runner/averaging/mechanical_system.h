// A simple mechanical control system (1.8), (2.17) in coordinates q in R^n:
//   M(q) qdd + c(q; qd, qd) = F_0(q, qd) + sum_i F_i(q) u_i
// with M the kinetic-energy metric, c the velocity-quadratic (Christoffel)
// force, F_0 everything else (damping, state feedback (1.4)) and F_i the
// generalised force of a unit input i. The input vector fields are
// g_i = M^-1 F_i (for a motor on coordinate k, column k of M^-1 (2.17)).
// The interface is what the numerical symmetric product needs: a MuJoCo
// model (mujoco_system.h) or a closed-form system (the tests).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace finwing::averaging {

class MechanicalSystem {
 public:
  virtual ~MechanicalSystem() = default;
  virtual int dof() const = 0;
  virtual int inputs() const = 0;
  virtual std::vector<std::string> coordinate_names() const = 0;
  virtual Eigen::MatrixXd MassMatrix(const Eigen::VectorXd& q) const = 0;
  // c(q; v, v): homogeneous quadratic in v (any v-independent part, such as
  // gravity, cancels in the polarisation that uses it).
  virtual Eigen::VectorXd QuadraticForce(const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& v) const = 0;
  // F_i(q), a covector.
  virtual Eigen::VectorXd InputForce(int i, const Eigen::VectorXd& q) const = 0;
  // The acceleration of Y_0 (1.9): qdd with the vibrational inputs off.
  virtual Eigen::VectorXd DriftAcceleration(
      const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const = 0;
};

}  // namespace finwing::averaging
