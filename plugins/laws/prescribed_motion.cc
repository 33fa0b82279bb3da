#include "plugins/laws/prescribed_motion.h"

#include <cmath>

namespace finwing::laws {
namespace {

// Solves S x = b in place for symmetric positive definite S, n x n, of which
// the lower triangle is read and overwritten by its Cholesky factor L, with
// 1 / L_jj on the diagonal (divisions are slow; each pivot is used n times).
// The systems here have a handful of rows: a plain loop beats a general
// solver's set-up.
void CholeskySolveInPlace(Eigen::MatrixXd* s_mat, Eigen::VectorXd* b) {
  const auto n = static_cast<size_t>(s_mat->rows());
  double* l = s_mat->data();  // column major: l[i + j n] is row i, column j
  double* x = b->data();
  for (size_t j = 0; j < n; ++j) {
    double* l_j = l + j * n;
    double diagonal = l_j[j];
    for (size_t k = 0; k < j; ++k) diagonal -= l[j + k * n] * l[j + k * n];
    const double inverse_pivot = 1.0 / std::sqrt(diagonal);
    l_j[j] = inverse_pivot;
    for (size_t i = j + 1; i < n; ++i) {
      double sum = l_j[i];
      for (size_t k = 0; k < j; ++k) sum -= l[i + k * n] * l[j + k * n];
      l_j[i] = sum * inverse_pivot;
    }
  }
  for (size_t i = 0; i < n; ++i) {  // L y = b
    for (size_t k = 0; k < i; ++k) x[i] -= l[i + k * n] * x[k];
    x[i] *= l[i + i * n];
  }
  for (size_t i = n; i-- > 0;) {  // L^T x = y
    for (size_t k = i + 1; k < n; ++k) x[i] -= l[k + i * n] * x[k];
    x[i] *= l[i + i * n];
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
  const size_t np = dofs.size(), nf = free.size();
  const auto n = static_cast<size_t>(h.rows());
  out->qacc.resize(h.rows());
  out->tau.resize(static_cast<Eigen::Index>(np));
  out->h_ff.resize(static_cast<Eigen::Index>(nf),
                   static_cast<Eigen::Index>(nf));
  out->a_f.resize(static_cast<Eigen::Index>(nf));
  // H is symmetric: column j is row j, contiguous.
  const double* h_data = h.data();
  auto column = [&](int j) { return h_data + static_cast<size_t>(j) * n; };
  double* qacc = out->qacc.data();
  double* a_f = out->a_f.data();
  double* h_ff = out->h_ff.data();
  for (size_t k = 0; k < np; ++k) qacc[dofs[k]] = a_cmd[static_cast<long>(k)];
  for (size_t r = 0; r < nf; ++r) {
    const double* h_r = column(free[r]);
    double rhs = f[free[r]];
    for (size_t k = 0; k < np; ++k) rhs -= h_r[dofs[k]] * qacc[dofs[k]];
    a_f[r] = rhs;
    for (size_t c = 0; c <= r; ++c) h_ff[c * nf + r] = h_r[free[c]];
  }
  if (nf > 0) CholeskySolveInPlace(&out->h_ff, &out->a_f);
  for (size_t r = 0; r < nf; ++r) qacc[free[r]] = a_f[r];
  for (size_t k = 0; k < np; ++k) {
    const double* h_k = column(dofs[k]);
    double tau = -f[dofs[k]];
    for (size_t j = 0; j < n; ++j) tau += h_k[j] * qacc[j];
    out->tau[static_cast<long>(k)] = tau;
  }
}

}  // namespace finwing::laws
