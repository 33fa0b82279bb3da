#include "runner/analytic/dynamics.h"

#include <cmath>
#include <numbers>

namespace finwing::analytic {
namespace {

constexpr double kPi = std::numbers::pi;

// (v x b1) x v for planar v, b1: with g = (v x b1)_z, (0, 0, g) x v.
Vec2 CrossZ(double g, const Vec2& v) { return {-g * v.y(), g * v.x()}; }

}  // namespace

FoilAddedMass AddedMassOf(const std::string& form, double rho, double chord,
                          double span) {
  const double a = form == "flat_plate" ? chord / 2 : chord;
  FoilAddedMass am;
  am.m2 = kPi * rho * a * a * span;
  am.m3 = kPi * rho * a * a * a * a / 8 * span;
  return am;
}

FishDynamics::FishDynamics(const fish::Morphology& m)
    : chain_(m),
      rho_(m.density),
      v_inf_(m.velocity.x(), m.velocity.y()),
      added_mass_(m.added_mass),
      downwash_(m.downwash),
      downwash_strength_(m.downwash_form == "eq331" ? 2.0 : 1.0) {
  for (const Foil& f : chain_.foils()) {
    am_.push_back(AddedMassOf(m.added_mass_form, rho_,
                              chain_.link_table()[f.link].length, f.span));
  }
}

MatX FishDynamics::RigidMassMatrix(const VecX& q) const {
  const int n = dofs();
  const VecX zero = VecX::Zero(n);
  MatX mass = MatX::Zero(n, n);
  for (int k = 0; k < chain_.links(); ++k) {
    const Link& link = chain_.link_table()[k];
    const PointState mid = chain_.Point(q, zero, k, link.length / 2);
    const VecX a = chain_.AngleGradient(k);
    mass += link.mass * mid.jacobian.transpose() * mid.jacobian +
            link.inertia * a * a.transpose();
  }
  return mass;
}

MatX FishDynamics::AddedMassMatrix(const VecX& q) const {
  const int n = dofs();
  const VecX zero = VecX::Zero(n);
  MatX mass = MatX::Zero(n, n);
  if (!added_mass_) return mass;
  for (size_t f = 0; f < chain_.foils().size(); ++f) {
    const int k = chain_.foils()[f].link;
    const double l = chain_.link_table()[k].length;
    const PointState mid = chain_.Point(q, zero, k, l / 2);
    const VecX normal = mid.jacobian.transpose() * Perp(chain_.Angle(q, k));
    const VecX a = chain_.AngleGradient(k);
    mass +=
        am_[f].m2 * normal * normal.transpose() + am_[f].m3 * a * a.transpose();
  }
  return mass;
}

MatX FishDynamics::MassMatrix(const VecX& q) const {
  return RigidMassMatrix(q) + AddedMassMatrix(q);
}

void FishDynamics::LiftAndDrag(const VecX& q, const VecX& qdot, VecX* hydro,
                               std::vector<FoilState>* foils) const {
  const auto& table = chain_.foils();
  foils->assign(table.size(), FoilState());
  // Circulation factor g_j = (v_rel,j x b1_j)_z of the upstream foils, (3.19).
  std::vector<double> g(table.size(), 0.0);
  // (3.31) with the strength of docs/analytic.md: the velocity induced at p
  // by foil j, with r from foil j's quarter-chord point to p.
  auto induced = [&](int j, const Vec2& p) -> Vec2 {
    const Foil& fj = table[j];
    const Vec2 r = p - (*foils)[j].r_qc;
    const double r2 = r.squaredNorm();
    if (fj.c_gamma == 0 || r2 < 1e-24) return Vec2::Zero();
    const double span_factor =
        std::isinf(fj.vortex_span)
            ? 1.0
            : std::cos(std::atan(2 * std::sqrt(r2) / fj.vortex_span));
    const double lj = chain_.link_table()[fj.link].length;
    const double k = downwash_strength_ * fj.c_gamma * fj.cl * lj /
                     (4 * kPi * r2) * span_factor;
    // r x (v_rel x b1) = r x (0, 0, g) = (r_y g, -r_x g).
    return k * Vec2(r.y() * g[j], -r.x() * g[j]);
  };
  for (size_t i = 0; i < table.size(); ++i) {
    const Foil& f = table[i];
    const Link& link = chain_.link_table()[f.link];
    FoilState& s = (*foils)[i];
    // Step 1 / 6: the quarter-chord point (3.4), (3.5).
    const PointState qc = chain_.Point(q, qdot, f.link, link.length / 4);
    const Vec2 r_mid =
        chain_.Point(q, qdot, f.link, link.length / 2).r;  // (3.13)
    s.r_qc = qc.r;
    // Steps 4-5: the downwash of the foils upstream, (3.27) and (3.12).
    s.flow_qc = v_inf_;
    s.flow_mid = v_inf_;
    if (downwash_) {
      for (size_t j = 0; j < i; ++j) {
        s.flow_qc += induced(static_cast<int>(j), qc.r);
        s.flow_mid += induced(static_cast<int>(j), r_mid);
      }
    }
    // Steps 2 / 7: relative flow (3.24), (3.28).
    s.v_rel = s.flow_qc - qc.v;
    const Vec2 b1 = Dir(chain_.Angle(q, f.link));
    g[i] = Cross(s.v_rel, b1);
    // Steps 3 / 8: (3.25)-(3.26), (3.29)-(3.30), times the span.
    const double half_rho_l = 0.5 * rho_ * link.length * f.span;
    s.lift = half_rho_l * f.cl * CrossZ(g[i], s.v_rel);
    s.drag =
        half_rho_l * (f.cd_linear * s.v_rel + f.cd * std::fabs(g[i]) * s.v_rel);
    // Virtual work (3.32): the force acts at the quarter chord, so its
    // generalized force is J_qc^T f; this is (3.40)-(3.48) with the indices
    // of (3.44), (3.47) taken from (3.38)-(3.39).
    hydro->noalias() += qc.jacobian.transpose() * (s.lift + s.drag);
  }
}

void FishDynamics::AddedMassTerms(const VecX& q, const VecX& qdot,
                                  const std::vector<FoilState>& foils,
                                  MatX* mass, VecX* bias) const {
  // T_A = 1/2 m2 u_n^2 + 1/2 m3 adot^2 with u = v_mid - V, u_n = b2.u, the
  // midpoint flow V frozen (3.11). With n = J^T b2 (J the midpoint Jacobian):
  //   d/dt dT_A/dqdot = m2 (u_n' n + u_n ndot) + m3 addot grad(a)
  //   dT_A/dq         = m2 u_n (grad(a) (-b1.u) + (dv_mid/dq)^T b2)
  // where b2' = -adot b1, u_n' = -adot (b1.u) + b2.(J qddot + Jdot qdot),
  // ndot = -adot J^T b1 + Jdot^T b2, and Jdot^T b2 = (dv_mid/dq)^T b2 because
  // d^2 r / dq_i dq_j is symmetric. The qddot terms are M_A; the rest is
  //   C_A = m2 [(-adot u_b + b2.Jdot qdot) n - u_n adot J^T b1
  //             + u_n u_b grad(a)],  u_b = b1.u.
  for (size_t f = 0; f < chain_.foils().size(); ++f) {
    const int k = chain_.foils()[f].link;
    const double l = chain_.link_table()[k].length;
    const PointState mid = chain_.Point(q, qdot, k, l / 2);
    const double a = chain_.Angle(q, k);
    const double adot = chain_.AngleRate(qdot, k);
    const Vec2 b1 = Dir(a), b2 = Perp(a);
    const Vec2 u = mid.v - foils[f].flow_mid;
    const double un = b2.dot(u), ub = b1.dot(u);
    const VecX normal = mid.jacobian.transpose() * b2;
    const double m2 = am_[f].m2, m3 = am_[f].m3;
    mass->noalias() += m2 * normal * normal.transpose();
    chain_.AddAngleOuter(k, k, m3, mass);
    bias->noalias() += m2 * ((-adot * ub + b2.dot(mid.bias_accel)) * normal -
                             un * adot * (mid.jacobian.transpose() * b1));
    // + m2 u_n u_b grad(a).
    (*bias)[2] += m2 * un * ub;
    if (k > 0) (*bias)[2 + k] += m2 * un * ub;
  }
}

Evaluation FishDynamics::Evaluate(const VecX& q, const VecX& qdot) const {
  const int n = dofs();
  Evaluation e;
  e.mass = MatX::Zero(n, n);
  e.bias = VecX::Zero(n);
  e.hydro = VecX::Zero(n);
  // Rigid links: M from (3.8); C = sum m_k J_k^T Jdot_k qdot (virtual work of
  // the inertial forces; a planar link's I adot has no gyroscopic term).
  for (int k = 0; k < chain_.links(); ++k) {
    const Link& link = chain_.link_table()[k];
    const PointState mid = chain_.Point(q, qdot, k, link.length / 2);
    e.mass.noalias() += link.mass * mid.jacobian.transpose() * mid.jacobian;
    chain_.AddAngleOuter(k, k, link.inertia, &e.mass);
    e.bias.noalias() += link.mass * mid.jacobian.transpose() * mid.bias_accel;
    // (3.49): -b_d psidot on every link's angle.
    const double damping = link.bd * chain_.AngleRate(qdot, k);
    e.hydro[2] -= damping;
    if (k > 0) e.hydro[2 + k] -= damping;
  }
  LiftAndDrag(q, qdot, &e.hydro, &e.foils);
  if (added_mass_) AddedMassTerms(q, qdot, e.foils, &e.mass, &e.bias);
  return e;
}

double FishDynamics::KineticEnergy(const VecX& q, const VecX& qdot) const {
  return 0.5 * qdot.dot(RigidMassMatrix(q) * qdot);
}

Eigen::Vector3d FishDynamics::Momentum(const VecX& q, const VecX& qdot) const {
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  for (int k = 0; k < chain_.links(); ++k) {
    const Link& link = chain_.link_table()[k];
    const PointState mid = chain_.Point(q, qdot, k, link.length / 2);
    h.head<2>() += link.mass * mid.v;
    h[2] += link.mass * Cross(mid.r, mid.v) +
            link.inertia * chain_.AngleRate(qdot, k);
  }
  return h;
}

}  // namespace finwing::analytic
