#include "runner/analytic/appendix_b1.h"

#include <cmath>

namespace finwing::analytic {
namespace {

// The appendix's sequential, 1-based notation: l(i), m(i), I(i), phi(i) for
// the links i = 1..2L, the body apart.
struct Sequential {
  Sequential(const Chain& chain, const VecX& q)
      : t(chain.link_table()), q(q), n2(chain.links() - 1) {}
  double l(int i) const { return t[i].length; }
  double m(int i) const { return t[i].mass; }
  double inertia(int i) const { return t[i].inertia; }
  double phi(int i) const { return q[2 + i]; }
  // sum_{j=from}^{2L} m_j
  double mass_from(int from) const {
    double s = 0;
    for (int j = from; j <= n2; ++j) s += m(j);
    return s;
  }
  const std::vector<Link>& t;
  const VecX& q;
  const int n2;  // 2L
};

}  // namespace

MatX AppendixB1MassMatrix(const Chain& chain, const VecX& q) {
  const Sequential a(chain, q);
  const int n2 = a.n2;
  const double mb = a.t[0].mass, lb = a.t[0].length, ib = a.t[0].inertia;
  const double th = q[2];
  auto l = [&](int i) { return a.l(i); };
  auto m = [&](int i) { return a.m(i); };
  auto inertia = [&](int i) { return a.inertia(i); };
  auto phi = [&](int i) { return a.phi(i); };
  auto mass_from = [&](int from) { return a.mass_from(from); };
  MatX M = MatX::Zero(3 + n2, 3 + n2);
  // M_r.
  M(0, 0) = M(1, 1) = mb + mass_from(1);
  double m13 = mb * lb / 2 * std::sin(th);
  double m23 = -mb * lb / 2 * std::cos(th);
  for (int i = 1; i <= n2; ++i) {
    double s = lb * std::sin(th) + l(i) / 2 * std::sin(phi(i) + th);
    double c = lb * std::cos(th) + l(i) / 2 * std::cos(phi(i) + th);
    for (int j = 1; j <= i - 1; ++j) {
      s += l(j) * std::sin(phi(j) + th);
      c += l(j) * std::cos(phi(j) + th);
    }
    m13 += m(i) * s;
    m23 -= m(i) * c;
  }
  M(0, 2) = M(2, 0) = m13;
  M(1, 2) = M(2, 1) = m23;
  double m33 = ib;
  for (int i = 1; i <= n2; ++i) m33 += inertia(i);
  double body_part = lb * mb / 4;
  for (int i = 1; i <= n2; ++i) {
    double inner = lb + l(i) * std::cos(phi(i));
    for (int j = 1; j <= i - 1; ++j) inner += 2 * l(j) * std::cos(phi(j));
    body_part += m(i) * inner;
  }
  m33 += lb * body_part;
  for (int i = 1; i <= n2; ++i) {
    double bracket = l(i) * m(i) / 4;
    for (int j = i + 1; j <= n2; ++j) {
      double inner = l(i) + l(j) * std::cos(phi(j) - phi(i));
      for (int k = i + 1; k <= j - 1; ++k) {
        inner += 2 * l(k) * std::cos(phi(k) - phi(i));
      }
      bracket += m(j) * inner;
    }
    m33 += l(i) * bracket;
  }
  M(2, 2) = m33;
  // M_s.
  for (int i = 1; i <= n2; ++i) {
    M(2 + i, 2 + i) =
        inertia(i) + m(i) * l(i) * l(i) / 4 + l(i) * l(i) * mass_from(i + 1);
    for (int j = i + 1; j <= n2; ++j) {
      const double v = l(i) * l(j) / 2 * std::cos(phi(i) - phi(j)) *
                       (m(j) + 2 * mass_from(j + 1));
      M(2 + i, 2 + j) = M(2 + j, 2 + i) = v;
    }
  }
  // M_rs.
  for (int i = 1; i <= n2; ++i) {
    const double w = m(i) + 2 * mass_from(i + 1);
    M(0, 2 + i) = M(2 + i, 0) = l(i) / 2 * std::sin(phi(i) + th) * w;
    M(1, 2 + i) = M(2 + i, 1) = -l(i) / 2 * std::cos(phi(i) + th) * w;
    double own = l(i) / 2 + lb * std::cos(phi(i));
    for (int j = 1; j <= i - 1; ++j) own += l(j) * std::cos(phi(j) - phi(i));
    double v = inertia(i) + m(i) * l(i) / 2 * own;
    for (int j = i + 1; j <= n2; ++j) {
      double inner =
          lb * std::cos(phi(i)) + l(j) / 2 * std::cos(phi(j) - phi(i));
      for (int k = 1; k <= j - 1; ++k) {
        inner += l(k) * std::cos(phi(k) - phi(i));
      }
      v += l(i) * m(j) * inner;
    }
    M(2, 2 + i) = M(2 + i, 2) = v;
  }
  return M;
}

VecX AppendixB12Bias(const Chain& chain, const VecX& q, const VecX& qdot,
                     B12Variant variant) {
  const Sequential a(chain, q);
  const int n2 = a.n2;
  const double mb = a.t[0].mass, lb = a.t[0].length;
  const double th = q[2];
  auto l = [&](int i) { return a.l(i); };
  auto m = [&](int i) { return a.m(i); };
  auto phi = [&](int i) { return a.phi(i); };
  auto mass_from = [&](int from) { return a.mass_from(from); };
  // w_i = m_i + 2 sum_{j>i} m_j, the weight that recurs in every element.
  auto w = [&](int i) { return m(i) + 2 * mass_from(i + 1); };
  const int n = 3 + n2;
  // c[k][a][b] for a <= b, 0-based generalized indices.
  std::vector<MatX> c(n, MatX::Zero(n, n));
  double c133 = lb * std::cos(th) * (mb + 2 * mass_from(1));
  double c233 = lb * std::sin(th) * (mb + 2 * mass_from(1));
  for (int i = 1; i <= n2; ++i) {
    c133 += l(i) * std::cos(phi(i) + th) * w(i);
    c233 += l(i) * std::sin(phi(i) + th) * w(i);
  }
  c[0](2, 2) = -c133 / 2;
  c[1](2, 2) = -c233 / 2;
  for (int i = 1; i <= n2; ++i) {
    double before = 0;  // sum_{j<i} l_j sin(phi_j - phi_i)
    for (int j = 1; j < i; ++j) before += l(j) * std::sin(phi(j) - phi(i));
    double after = 0;  // sum_{j>i} l_j sin(phi_i - phi_j) w_j
    for (int j = i + 1; j <= n2; ++j) {
      after += l(j) * std::sin(phi(i) - phi(j)) * w(j);
    }
    const int row = 2 + i;
    if (variant == B12Variant::kAsPrinted) {
      c[row](2, 2) =
          l(i) / 2 *
          (m(i) * before - lb * std::sin(phi(i)) * (m(i) + mass_from(i + 1)) +
           after - 2 * before * mass_from(i + 1));
    } else {
      c[row](2, 2) =
          l(i) / 2 * (w(i) * before - lb * std::sin(phi(i)) * w(i) - after);
    }
    const double c3 =
        l(i) / 2 * (lb * std::sin(phi(i)) * w(i) + after - before * w(i));
    c[0](row, row) = -l(i) / 2 * std::cos(phi(i) + th) * w(i);
    c[1](row, row) = -l(i) / 2 * std::sin(phi(i) + th) * w(i);
    c[2](row, row) = c3;
    c[0](2, row) = 2 * c[0](row, row);
    c[1](2, row) = 2 * c[1](row, row);
    c[2](2, row) = 2 * c3;
    for (int j = 1; j <= n2; ++j) {
      double v = 0;
      if (j < i) v = -l(i) * l(j) / 2 * std::sin(phi(j) - phi(i)) * w(i);
      if (j > i) v = l(i) * l(j) / 2 * std::sin(phi(i) - phi(j)) * w(j);
      c[2 + j](row, row) = v;
      c[2 + j](2, row) = 2 * v;
    }
  }
  VecX bias = VecX::Zero(n);
  for (int k = 0; k < n; ++k) {
    for (int r = 0; r < n; ++r) {
      for (int s = r; s < n; ++s) bias[k] -= c[k](r, s) * qdot[r] * qdot[s];
    }
  }
  return bias;
}

}  // namespace finwing::analytic
