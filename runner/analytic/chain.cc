#include "runner/analytic/chain.h"

#include <cmath>

namespace finwing::analytic {

Chain::Chain(const fish::Morphology& m) {
  Link body;
  body.length = m.body_length();
  body.mass = m.mass_body;
  body.inertia = m.body_inertia();
  body.bd = m.bd_body;
  body.foil = 0;
  links_.push_back(body);
  for (int i = 0; i < m.links; ++i) {
    Link ped;
    ped.length = m.peduncle_length(i);
    ped.mass = m.mass_peduncle[i];
    ped.inertia = m.peduncle_inertia(i);
    ped.bd = m.bd_peduncle[i];
    links_.push_back(ped);
    Link fin;
    fin.length = m.fin_length(i);
    fin.mass = m.mass_fin[i];
    fin.inertia = m.fin_inertia(i);
    fin.bd = m.bd_fin[i];
    fin.foil = i + 1;
    links_.push_back(fin);
  }
  for (int f = 0; f <= m.links; ++f) {
    Foil foil;
    foil.link = f == 0 ? 0 : 2 * f;
    foil.cl = m.cl[f];
    foil.cd = m.cd[f];
    foil.cd_linear = m.cd_linear[f];
    foil.c_gamma = m.c_gamma[f];
    foil.span = m.span[f];
    foil.vortex_span = m.vortex_span[f];
    foils_.push_back(foil);
  }
}

double Chain::Angle(const VecX& q, int k) const {
  return k == 0 ? q[2] : q[2] + q[2 + k];
}

double Chain::AngleRate(const VecX& qdot, int k) const {
  return k == 0 ? qdot[2] : qdot[2] + qdot[2 + k];
}

VecX Chain::AngleGradient(int k) const {
  VecX a = VecX::Zero(dofs());
  a[2] = 1.0;
  if (k > 0) a[2 + k] = 1.0;
  return a;
}

void Chain::AddAngleOuter(int j, int k, double w, MatX* m) const {
  const int rows[2] = {2, 2 + j};
  const int cols[2] = {2, 2 + k};
  for (int r = 0; r < (j > 0 ? 2 : 1); ++r) {
    for (int c = 0; c < (k > 0 ? 2 : 1); ++c) (*m)(rows[r], cols[c]) += w;
  }
}

PointState Chain::Point(const VecX& q, const VecX& qdot, int k,
                        double s) const {
  // r = r_b - sum_{n<k} l_n e(a_n) - s e(a_k): (3.35)-(3.36) with
  // cos(t + pi) = -cos t. The partial derivative with respect to a_n is
  // -c_n e_perp(a_n); a_n depends on theta_b and phi_n only, which gives
  // (3.37)-(3.39). Differentiating twice, d/dt(-c e_perp(a) adot) =
  // c e(a) adot^2 - c e_perp(a) addot, so Jdot qdot = sum c_n adot_n^2 e(a_n).
  PointState p;
  p.jacobian = PointJacobian::Zero(2, dofs());
  p.jacobian(0, 0) = 1.0;
  p.jacobian(1, 1) = 1.0;
  p.r = Vec2(q[0], q[1]);
  p.v = Vec2(qdot[0], qdot[1]);
  for (int n = 0; n <= k; ++n) {
    const double c = n < k ? links_[n].length : s;
    const double a = Angle(q, n);
    const double adot = AngleRate(qdot, n);
    const Vec2 dir(std::cos(a), std::sin(a));  // e(a); e_perp = (-sin, cos)
    const Vec2 column = -c * Vec2(-dir.y(), dir.x());
    p.r -= c * dir;
    p.v += column * adot;
    p.jacobian.col(2) += column;
    if (n > 0) p.jacobian.col(2 + n) += column;
    p.bias_accel += c * adot * adot * dir;
  }
  return p;
}

}  // namespace finwing::analytic
