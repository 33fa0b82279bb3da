#include "plugins/laws/prescribed_motion.h"

#include <cmath>

namespace finwing::laws {
namespace {

// Solves S x = b in place for symmetric positive definite S, n x n, by
// S = L D L^T: the lower triangle is read and overwritten by L (unit
// diagonal, not stored) and D on the diagonal. No square roots: on these
// small systems the pivots' latency is the cost. `inverse_pivots` and
// `scratch` hold n values each. A size known at compile time unrolls it.
template <size_t kFixed = 0>
void LdltSolveInPlace(size_t n_runtime, double* l, double* x,
                      double* inverse_pivots, double* scratch) {
  const size_t n = kFixed ? kFixed : n_runtime;  // column major, n x n
  auto at = [&](size_t row, size_t col) -> double& { return l[row + col * n]; };
  for (size_t j = 0; j < n; ++j) {
    double pivot = at(j, j);
    for (size_t k = 0; k < j; ++k) {
      scratch[k] = at(j, k) * at(k, k);  // L_jk D_k
      pivot -= at(j, k) * scratch[k];
    }
    at(j, j) = pivot;
    inverse_pivots[j] = 1.0 / pivot;
    for (size_t i = j + 1; i < n; ++i) {
      double sum = at(i, j);
      for (size_t k = 0; k < j; ++k) sum -= at(i, k) * scratch[k];
      at(i, j) = sum * inverse_pivots[j];
    }
  }
  for (size_t i = 0; i < n; ++i) {  // L y = b
    for (size_t k = 0; k < i; ++k) x[i] -= at(i, k) * x[k];
  }
  for (size_t i = n; i-- > 0;) {  // L^T x = D^-1 y
    x[i] *= inverse_pivots[i];
    for (size_t k = i + 1; k < n; ++k) x[i] -= at(k, i) * x[k];
  }
}

// The free block of a planar body has 3 dofs, of a free body 6.
void LdltSolveInPlace(Eigen::MatrixXd* s_mat, Eigen::VectorXd* b,
                      Eigen::VectorXd* inverse_pivots,
                      Eigen::VectorXd* scratch) {
  const auto n = static_cast<size_t>(s_mat->rows());
  double* l = s_mat->data();
  double* x = b->data();
  double* p = inverse_pivots->data();
  double* w = scratch->data();
  switch (n) {
    case 3:
      return LdltSolveInPlace<3>(n, l, x, p, w);
    case 6:
      return LdltSolveInPlace<6>(n, l, x, p, w);
    default:
      return LdltSolveInPlace<>(n, l, x, p, w);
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
  out->inverse_pivots.resize(static_cast<Eigen::Index>(nf));
  out->scratch.resize(static_cast<Eigen::Index>(nf));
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
  if (nf > 0) {
    LdltSolveInPlace(&out->h_ff, &out->a_f, &out->inverse_pivots,
                     &out->scratch);
  }
  for (size_t r = 0; r < nf; ++r) qacc[free[r]] = a_f[r];
  for (size_t k = 0; k < np; ++k) {
    const double* h_k = column(dofs[k]);
    double tau = -f[dofs[k]];
    for (size_t j = 0; j < n; ++j) tau += h_k[j] * qacc[j];
    out->tau[static_cast<long>(k)] = tau;
  }
}

}  // namespace finwing::laws
