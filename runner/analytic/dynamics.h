// The equations of motion M(q) qddot + C(q, qdot) = F_Hydro + u of the
// multi-link fish (3.14), (3.51): rigid-body mass matrix from the kinetic
// energy (3.8), velocity terms by virtual work, added mass (3.9)-(3.13),
// lift, drag and rotational damping (3.15), (3.16), (3.49) with the downwash
// computed foil after foil (Sec. 3.2.4.1, steps 1-9), all projected on the
// generalized coordinates by virtual work (3.32)-(3.48). Independent of
// plugins/: every formula is written here from the dissertation.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "models/generator/morphology.h"
#include "runner/analytic/chain.h"

namespace finwing::analytic {

// Added mass of one foil (3.9): nothing along the chord, m2 along b2, m3 about
// the span axis, per unit depth times the span.
struct FoilAddedMass {
  double m2 = 0;  // [kg]
  double m3 = 0;  // [kg m^2]
};

// "ellipse": (3.9) as printed, m2 = pi rho l^2, m3 = pi rho l^4 / 8;
// "flat_plate": the same with the semi-chord l / 2 in place of l.
FoilAddedMass AddedMassOf(const std::string& form, double rho, double chord,
                          double span);

// Per-foil quantities of one evaluation (for output and tests).
struct FoilState {
  Vec2 r_qc = Vec2::Zero();      // quarter-chord point [m]
  Vec2 flow_qc = Vec2::Zero();   // v_inf + downwash at the quarter chord
  Vec2 flow_mid = Vec2::Zero();  // v_inf + downwash at the midpoint (3.12)
  Vec2 v_rel = Vec2::Zero();     // (3.24), (3.28)
  Vec2 lift = Vec2::Zero();      // (3.25), (3.29) times span [N]
  Vec2 drag = Vec2::Zero();      // (3.26), (3.30) times span [N]
};

struct Evaluation {
  MatX mass;   // M(q), with M_A when the added mass is on
  VecX bias;   // C(q, qdot), with C_A when the added mass is on
  VecX hydro;  // F_Hydro = f_L + f_D + m_L + m_D + m_damp
  std::vector<FoilState> foils;
};

class FishDynamics {
 public:
  // Reads the lengths, masses, coefficients, fluid and the switches
  // added_mass, downwash, downwash_form, added_mass_form, the same keys the
  // MJCF generator writes into the plugin configuration.
  explicit FishDynamics(const fish::Morphology& morphology);

  const Chain& chain() const { return chain_; }
  int dofs() const { return chain_.dofs(); }
  bool added_mass() const { return added_mass_; }
  bool downwash() const { return downwash_; }
  const std::vector<FoilAddedMass>& added_masses() const { return am_; }

  // Rigid-body mass matrix of (3.8): sum_k m_k J_k^T J_k + I_k a_k a_k^T
  // with J_k the Jacobian of link k's midpoint and a_k = d a_k / dq.
  MatX RigidMassMatrix(const VecX& q) const;
  // M_A = sum over foils m2 (b2^T J_mid)^T (b2^T J_mid) + m3 a a^T.
  MatX AddedMassMatrix(const VecX& q) const;
  // The mass matrix of the equations of motion.
  MatX MassMatrix(const VecX& q) const;
  // Everything at (q, qdot).
  Evaluation Evaluate(const VecX& q, const VecX& qdot) const;

  // Kinetic energy (3.8) of the links (no fluid) [J].
  double KineticEnergy(const VecX& q, const VecX& qdot) const;
  // Linear momentum (x, y) [kg m/s] and angular momentum about the inertial
  // origin [kg m^2/s] of the links.
  Eigen::Vector3d Momentum(const VecX& q, const VecX& qdot) const;

 private:
  // Adds the lift and drag of every foil (steps 1-9) to `hydro` and fills
  // `foils` with the local flows the added mass needs.
  void LiftAndDrag(const VecX& q, const VecX& qdot, VecX* hydro,
                   std::vector<FoilState>* foils) const;
  // Velocity terms C_A of the added mass with the local midpoint flow frozen
  // (docs/analytic.md): the Euler-Lagrange terms of T_A (3.10) for a flow
  // that does not depend on q, qdot or t.
  void AddedMassTerms(const VecX& q, const VecX& qdot,
                      const std::vector<FoilState>& foils, MatX* mass,
                      VecX* bias) const;

  Chain chain_;
  double rho_ = 0;
  Vec2 v_inf_ = Vec2::Zero();
  bool added_mass_ = true;
  bool downwash_ = true;
  double downwash_strength_ = 1;  // 1: kutta (3.19)+(3.20); 2: (3.31)
  std::vector<FoilAddedMass> am_;
};

}  // namespace finwing::analytic
