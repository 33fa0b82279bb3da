// The equations of motion with some coordinates prescribed (Sec. 3.2.5,
// (3.55), (3.62)). Pure functions: no MuJoCo types.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace finwing::laws {

struct PrescribedMotion {
  Eigen::VectorXd qacc;  // every coordinate's acceleration
  Eigen::VectorXd tau;   // the generalised forces on the prescribed dofs
  Eigen::MatrixXd c_pp;  // workspace: [M^-1]_PP, factored in place
};

// The right-hand sides [f, E_P] (nv x (1 + n)) whose solutions with the mass
// matrix SolvePrescribedMotion takes; E_P are the unit columns of the
// prescribed dofs P.
void PrescribedRightHandSides(const Eigen::VectorXd& f,
                              const std::vector<int>& dofs,
                              Eigen::MatrixXd* rhs);

// Solves  M a = f + E_P tau,  a_P = a_cmd  for a and tau, given
// x = M^-1 [f, E_P] (the solutions of PrescribedRightHandSides). With
// x0 = M^-1 f and C = M^-1 E_P:
//   tau = (C_P)^-1 (a_cmd - x0_P),  a = x0 + C tau,
// C_P = [M^-1]_PP being the inverse of the Schur complement (3.62). With no
// prescribed dof, a = M^-1 f.
void SolvePrescribedMotion(const Eigen::MatrixXd& x,
                           const std::vector<int>& dofs,
                           const Eigen::VectorXd& a_cmd, PrescribedMotion* out);

}  // namespace finwing::laws
