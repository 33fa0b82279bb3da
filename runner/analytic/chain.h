// Kinematics of the planar multi-link fish in the dissertation's coordinates
// (Sec. 3.2.1): q = (x, y, theta_b, phi_1, ..., phi_2L) with the body-relative
// angles (3.2), (3.7) numbered sequentially as in App. B.1 (odd: peduncles,
// even: fins). Written from (3.1)-(3.5) and (3.35)-(3.39); shares no code with
// plugins/.
//
// Link k (k = 0 the body, k = 1..2L the peduncles and fins) has the inertial
// chord angle a_k = theta_b + phi_k (a_0 = theta_b); its chord axis
// b1 = e(a_k) = (cos a_k, sin a_k) points from its trailing edge to its
// leading edge, the link lies along -b1 from its leading edge, and
// b2 = e_perp(a_k) = (-sin a_k, cos a_k). With psi_k = a_k + pi (3.1) this is
// the dissertation's r_TE = r_LE + l (cos psi, sin psi).
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "models/generator/morphology.h"

namespace finwing::analytic {

using Vec2 = Eigen::Vector2d;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
// At most 3 + 2 * 32 generalized coordinates (Morphology allows L <= 32):
// point Jacobians live on the stack, the right-hand side allocates less.
inline constexpr int kMaxDofs = 3 + 2 * 32;
using PointJacobian =
    Eigen::Matrix<double, 2, Eigen::Dynamic, Eigen::ColMajor, 2, kMaxDofs>;

// One rigid link of the chain.
struct Link {
  double length = 0;   // l_k [m]
  double mass = 0;     // m_k [kg]
  double inertia = 0;  // I_k about the midpoint [kg m^2]
  double bd = 0;       // rotational damping b_d of (3.49) [N m s/rad]
  int foil = -1;       // index into Chain::foils, -1 for a peduncle
};

// A lifting surface (the body and every fin, Sec. 3.2.3); peduncles carry no
// hydrodynamic load (3.2.4.1).
struct Foil {
  int link = 0;            // the link it is
  double cl = 0;           // C_L [-]
  double cd = 0;           // C_D [-]
  double cd_linear = 0;    // C_D,linear [m/s]
  double c_gamma = 1;      // C_Gamma [-]
  double span = 1;         // force multiplier b [m] (1: per unit depth)
  double vortex_span = 0;  // b of (3.20) [m]; inf: the 2-D limit (3.21)
};

// A point on link k at distance `s` behind its leading edge, evaluated at
// (q, qdot): position, velocity, the Jacobian dr/dq (2 x n) and the
// velocity-product acceleration Jdot qdot.
struct PointState {
  Vec2 r = Vec2::Zero();
  Vec2 v = Vec2::Zero();
  PointJacobian jacobian;
  Vec2 bias_accel = Vec2::Zero();
};

class Chain {
 public:
  explicit Chain(const fish::Morphology& morphology);

  int links() const { return static_cast<int>(links_.size()); }  // 2L + 1
  int dofs() const { return 3 + links() - 1; }                   // 3 + 2L
  const std::vector<Link>& link_table() const { return links_; }
  const std::vector<Foil>& foils() const { return foils_; }

  // Inertial chord angle a_k and its rate.
  double Angle(const VecX& q, int k) const;
  double AngleRate(const VecX& qdot, int k) const;
  // d a_k / dq (1 x n as a column): 1 for theta_b and for phi_k.
  VecX AngleGradient(int k) const;
  // Adds w * grad(a_j) grad(a_k)^T to `m` (the sparse outer product).
  void AddAngleOuter(int j, int k, double w, MatX* m) const;

  // The point at distance s behind the leading edge of link k (3.35)-(3.39).
  // The leading edge of link k is the trailing edge of link k-1 (3.3).
  PointState Point(const VecX& q, const VecX& qdot, int k, double s) const;

 private:
  std::vector<Link> links_;
  std::vector<Foil> foils_;
};

// e(a) = (cos a, sin a) and its derivative e_perp(a) = (-sin a, cos a).
inline Vec2 Dir(double a) { return {std::cos(a), std::sin(a)}; }
inline Vec2 Perp(double a) { return {-std::sin(a), std::cos(a)}; }
// z component of the planar cross product a x b.
inline double Cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace finwing::analytic
