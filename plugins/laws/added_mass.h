// Added mass of a thin foil (Sec. 3.2.2.1) and the fluid's reaction on it.
// Pure functions: no MuJoCo types. World frame, SI units.
#pragma once

#include <Eigen/Dense>

namespace finwing::laws {

using Vec3 = Eigen::Vector3d;

enum class AddedMassForm {
  kSlenderEllipse,  // (3.9) as printed: m_A2 = pi rho l^2, m_A3 = pi rho l^4/8
  kFlatPlate,       // semi-chord a = l/2: pi rho a^2, pi rho a^4 / 8
};

// Added mass of one foil: zero along the chord b1, m2 along the normal b2,
// m3 about the span axis e3; already multiplied by the span.
struct AddedMass {
  double m2 = 0;  // [kg]
  double m3 = 0;  // [kg m^2]
};

AddedMass FoilAddedMass(AddedMassForm form, double rho, double chord,
                        double span);

// Kinetic energy of the fluid (3.10) for one foil: T_A = 1/2 m2 (b2.u)^2 +
// 1/2 m3 (e3.omega)^2, with u = v_mid - v_flow the midpoint velocity relative
// to the local flow (minus v_inf,rel of (3.11)).
double FluidKineticEnergy(const AddedMass& am, const Vec3& b2, const Vec3& e3,
                          const Vec3& u, const Vec3& omega);

struct Wrench {
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
};

// Velocity-dependent part of the fluid's reaction on the foil (Kirchhoff's
// equations in the world frame, equal to Fossen's relative-velocity form for a
// flow that is uniform and steady about the foil): with the fluid impulse
// P = m2 (b2.u) b2 and H = m3 (e3.omega) e3 the reaction is
//   F = -dP/dt,  M = -dH/dt - u x P,
// evaluated with the accelerations set to their velocity-dependent (bias)
// parts: a_bias_normal = b2.a_bias of the midpoint and alpha_bias_spin =
// e3.alpha_bias of the foil, the only components P and H see. The
// acceleration-dependent part -A (a - a_bias) is the mass matrix term.
// The moment is about the midpoint.
Wrench AddedMassBiasWrench(const AddedMass& am, const Vec3& b2, const Vec3& e3,
                           const Vec3& u, const Vec3& omega,
                           double a_bias_normal, double alpha_bias_spin);

// The acceleration-dependent part of the same reaction, -A (a - a_bias):
// force -m2 a_normal b2 at the midpoint and moment -m3 alpha_spin e3, with
// a_normal = b2.J_p(p_mid) qacc and alpha_spin = e3.J_r qacc (the parts of
// the midpoint's and the foil's accelerations without their bias). With
// AddedMassBiasWrench it is the whole reaction -dP/dt, -dH/dt - u x P.
Wrench AddedMassAccelerationWrench(const AddedMass& am, const Vec3& b2,
                                   const Vec3& e3, double a_normal,
                                   double alpha_spin);

}  // namespace finwing::laws
