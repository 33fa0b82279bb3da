// The equations of motion with some coordinates prescribed (Sec. 3.2.5,
// (3.55), (3.62)). Pure functions: no MuJoCo types.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <vector>

namespace finwing::laws {

// Applies the inverse of the mass matrix (rigid body plus added mass) to the
// columns of a matrix.
using MassInverse = std::function<Eigen::MatrixXd(const Eigen::MatrixXd&)>;

struct PrescribedMotion {
  Eigen::VectorXd qacc;  // every coordinate's acceleration
  Eigen::VectorXd tau;   // the generalised forces on the prescribed dofs
};

// Solves  M a = f + E_P tau,  a_P = a_cmd  for a and tau, with E_P the unit
// columns of the prescribed dofs P. With x = M^-1 f and C = M^-1 E_P:
//   tau = (C_P)^-1 (a_cmd - x_P),  a = x + C tau,
// C_P = [M^-1]_PP being the inverse of the Schur complement (3.62). With no
// prescribed dof, a = M^-1 f.
PrescribedMotion SolvePrescribedMotion(const MassInverse& mass_inverse,
                                       const Eigen::VectorXd& f,
                                       const std::vector<int>& dofs,
                                       const Eigen::VectorXd& a_cmd);

}  // namespace finwing::laws
