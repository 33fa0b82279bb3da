#include "plugins/laws/prescribed_motion.h"

namespace finwing::laws {

void PrescribedRightHandSides(const Eigen::VectorXd& f,
                              const std::vector<int>& dofs,
                              Eigen::MatrixXd* rhs) {
  const auto n = static_cast<Eigen::Index>(dofs.size());
  rhs->setZero(f.size(), n + 1);
  rhs->col(0) = f;
  for (Eigen::Index k = 0; k < n; ++k) (*rhs)(dofs[k], k + 1) = 1.0;
}

void SolvePrescribedMotion(const Eigen::MatrixXd& x,
                           const std::vector<int>& dofs,
                           const Eigen::VectorXd& a_cmd,
                           PrescribedMotion* out) {
  const auto n = static_cast<Eigen::Index>(dofs.size());
  const Eigen::Index nv = x.rows();
  out->qacc = x.col(0);
  out->tau.resize(n);
  if (n == 0) return;
  // In place, so that a solver calling this at every evaluation allocates
  // nothing after the first.
  out->c_pp.resize(n, n);
  for (Eigen::Index r = 0; r < n; ++r) {
    out->tau[r] = a_cmd[r] - out->qacc[dofs[r]];
    for (Eigen::Index c = 0; c < n; ++c) out->c_pp(r, c) = x(dofs[r], c + 1);
  }
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(out->c_pp);
  llt.solveInPlace(out->tau);
  for (Eigen::Index c = 0; c < n; ++c) {
    for (Eigen::Index i = 0; i < nv; ++i) {
      out->qacc[i] += x(i, c + 1) * out->tau[c];
    }
  }
}

}  // namespace finwing::laws
