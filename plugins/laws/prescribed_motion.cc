#include "plugins/laws/prescribed_motion.h"

#include <cmath>

namespace finwing::laws {
namespace {

// Solves S x = b in place for symmetric positive definite S, n x n, of which
// the lower triangle is read and overwritten by its Cholesky factor. The
// systems here have a handful of rows: a plain loop beats a general solver's
// set-up.
void CholeskySolveInPlace(Eigen::MatrixXd* s_mat, Eigen::VectorXd* b) {
  Eigen::MatrixXd& l = *s_mat;
  Eigen::VectorXd& x = *b;
  const Eigen::Index n = l.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    double diagonal = l(j, j);
    for (Eigen::Index k = 0; k < j; ++k) diagonal -= l(j, k) * l(j, k);
    const double pivot = std::sqrt(diagonal);
    l(j, j) = pivot;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double sum = l(i, j);
      for (Eigen::Index k = 0; k < j; ++k) sum -= l(i, k) * l(j, k);
      l(i, j) = sum / pivot;
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {  // L y = b
    for (Eigen::Index k = 0; k < i; ++k) x[i] -= l(i, k) * x[k];
    x[i] /= l(i, i);
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {  // L^T x = y
    for (Eigen::Index k = i + 1; k < n; ++k) x[i] -= l(k, i) * x[k];
    x[i] /= l(i, i);
  }
}

}  // namespace

std::vector<int> OtherDofs(int n, const std::vector<int>& dofs) {
  std::vector<bool> prescribed(static_cast<size_t>(n), false);
  for (int i : dofs) prescribed[static_cast<size_t>(i)] = true;
  std::vector<int> free;
  for (int i = 0; i < n; ++i) {
    if (!prescribed[static_cast<size_t>(i)]) free.push_back(i);
  }
  return free;
}

void SolvePrescribedMotion(const Eigen::MatrixXd& h, const Eigen::VectorXd& f,
                           const std::vector<int>& dofs,
                           const std::vector<int>& free,
                           const Eigen::VectorXd& a_cmd,
                           PrescribedMotion* out) {
  const auto np = static_cast<Eigen::Index>(dofs.size());
  const auto nf = static_cast<Eigen::Index>(free.size());
  out->qacc.resize(h.rows());
  out->tau.resize(np);
  for (Eigen::Index k = 0; k < np; ++k) out->qacc[dofs[k]] = a_cmd[k];
  if (nf > 0) {
    out->h_ff.resize(nf, nf);
    out->a_f.resize(nf);
    for (Eigen::Index r = 0; r < nf; ++r) {
      double rhs = f[free[r]];
      for (Eigen::Index k = 0; k < np; ++k) {
        rhs -= h(free[r], dofs[k]) * a_cmd[k];
      }
      out->a_f[r] = rhs;
      for (Eigen::Index c = 0; c <= r; ++c) {
        out->h_ff(r, c) = h(free[r], free[c]);
      }
    }
    CholeskySolveInPlace(&out->h_ff, &out->a_f);
    for (Eigen::Index r = 0; r < nf; ++r) out->qacc[free[r]] = out->a_f[r];
  }
  for (Eigen::Index k = 0; k < np; ++k) {
    double tau = -f[dofs[k]];
    for (Eigen::Index j = 0; j < h.cols(); ++j) {
      tau += h(dofs[k], j) * out->qacc[j];
    }
    out->tau[k] = tau;
  }
}

}  // namespace finwing::laws
