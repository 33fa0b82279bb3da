// The equations of motion with some coordinates prescribed (Sec. 3.2.5,
// (3.55), (3.62)). Pure functions: no MuJoCo types.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace finwing::laws {

struct PrescribedMotion {
  Eigen::VectorXd qacc;  // every coordinate's acceleration
  Eigen::VectorXd tau;   // the generalised forces on the prescribed dofs
  Eigen::MatrixXd h_ff;  // workspace: H_FF, factored in place
  Eigen::VectorXd a_f;   // workspace: the free accelerations
  Eigen::VectorXd inverse_pivots, scratch;  // workspace of the factor
};

// The coordinates 0..n-1 that are not in `dofs`, in increasing order.
std::vector<int> OtherDofs(int n, const std::vector<int>& dofs);

// Solves  H a = f + E_P tau,  a_P = a_cmd  for a and tau, H symmetric
// positive definite, P = `dofs` the prescribed coordinates and F = `free`
// the others (OtherDofs). The rows F carry no unknown force:
//   H_FF a_F = f_F - H_FP a_cmd,
// and the rows P give the forces that achieve the prescription:
//   tau = H_PF a_F + H_PP a_cmd - f_P.
// Eliminating a_F from these is the Schur complement of (3.62). With no
// prescribed dof, a = H^-1 f; with every dof prescribed, tau = H a_cmd - f.
// Allocates nothing once `out` has been used with the same sizes.
void SolvePrescribedMotion(const Eigen::MatrixXd& h, const Eigen::VectorXd& f,
                           const std::vector<int>& dofs,
                           const std::vector<int>& free,
                           const Eigen::VectorXd& a_cmd, PrescribedMotion* out);

}  // namespace finwing::laws
