#include "plugins/laws/prescribed_motion.h"

namespace finwing::laws {

PrescribedMotion SolvePrescribedMotion(const MassInverse& mass_inverse,
                                       const Eigen::VectorXd& f,
                                       const std::vector<int>& dofs,
                                       const Eigen::VectorXd& a_cmd) {
  const Eigen::Index nv = f.size();
  const Eigen::Index n = static_cast<Eigen::Index>(dofs.size());
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nv, n + 1);
  rhs.col(0) = f;
  for (Eigen::Index k = 0; k < n; ++k) rhs(dofs[k], k + 1) = 1.0;
  const Eigen::MatrixXd x = mass_inverse(rhs);
  PrescribedMotion out;
  out.qacc = x.col(0);
  out.tau = Eigen::VectorXd::Zero(n);
  if (n == 0) return out;
  Eigen::MatrixXd c_pp(n, n);
  Eigen::VectorXd residual(n);
  for (Eigen::Index r = 0; r < n; ++r) {
    residual[r] = a_cmd[r] - out.qacc[dofs[r]];
    for (Eigen::Index c = 0; c < n; ++c) c_pp(r, c) = x(dofs[r], c + 1);
  }
  out.tau = c_pp.ldlt().solve(residual);
  out.qacc += x.rightCols(n) * out.tau;
  return out;
}

}  // namespace finwing::laws
