#include "plugins/laws/added_mass.h"

#include <numbers>

namespace finwing::laws {

AddedMass FoilAddedMass(AddedMassForm form, double rho, double chord,
                        double span) {
  const double a = form == AddedMassForm::kFlatPlate ? 0.5 * chord : chord;
  const double a2 = a * a;
  AddedMass am;
  am.m2 = std::numbers::pi * rho * a2 * span;
  am.m3 = std::numbers::pi * rho * a2 * a2 / 8.0 * span;
  return am;
}

double FluidKineticEnergy(const AddedMass& am, const Vec3& b2, const Vec3& e3,
                          const Vec3& u, const Vec3& omega) {
  const double un = b2.dot(u);
  const double w = e3.dot(omega);
  return 0.5 * am.m2 * un * un + 0.5 * am.m3 * w * w;
}

Wrench AddedMassBiasWrench(const AddedMass& am, const Vec3& b2, const Vec3& e3,
                           const Vec3& u, const Vec3& omega,
                           double a_bias_normal, double alpha_bias_spin) {
  const Vec3 b2_dot = omega.cross(b2);
  const Vec3 e3_dot = omega.cross(e3);
  const double un = b2.dot(u);
  const double w = e3.dot(omega);
  const Vec3 impulse = am.m2 * un * b2;
  // d/dt [m2 (b2.u) b2] with du/dt = a_bias (frozen local flow).
  const Vec3 impulse_dot =
      am.m2 * ((b2_dot.dot(u) + a_bias_normal) * b2 + un * b2_dot);
  // d/dt [m3 (e3.omega) e3] with domega/dt = alpha_bias; e3_dot.omega = 0.
  const Vec3 angular_dot = am.m3 * (alpha_bias_spin * e3 + w * e3_dot);
  Wrench out;
  out.force = -impulse_dot;
  out.moment = -angular_dot - u.cross(impulse);
  return out;
}

Wrench AddedMassAccelerationWrench(const AddedMass& am, const Vec3& b2,
                                   const Vec3& e3, double a_normal,
                                   double alpha_spin) {
  Wrench out;
  out.force = -am.m2 * a_normal * b2;
  out.moment = -am.m3 * alpha_spin * e3;
  return out;
}

}  // namespace finwing::laws
