// The added-mass laws (plugins/laws/added_mass.h): (3.9), the fluid's
// kinetic energy (3.10), and Kirchhoff's reaction against Fossen's planar
// relative-velocity form, written independently in body axes.
#include "plugins/laws/added_mass.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace finwing::laws {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(AddedMassLaws, Equation39AndTheFlatPlateForm) {
  const AddedMass ellipse =
      FoilAddedMass(AddedMassForm::kSlenderEllipse, 1000, 0.1, 2.0);
  EXPECT_NEAR(ellipse.m2, kPi * 1000 * 0.01 * 2.0, 1e-12);
  EXPECT_NEAR(ellipse.m3, kPi * 1000 * 1e-4 / 8 * 2.0, 1e-12);
  const AddedMass plate =
      FoilAddedMass(AddedMassForm::kFlatPlate, 1000, 0.1, 2.0);
  EXPECT_NEAR(plate.m2, ellipse.m2 / 4, 1e-12);   // semi-chord: (l/2)^2
  EXPECT_NEAR(plate.m3, ellipse.m3 / 16, 1e-12);  // (l/2)^4
}

TEST(AddedMassLaws, KineticEnergySeesOnlyNormalTranslationAndSpin) {
  const AddedMass am{3.0, 0.5};
  const Vec3 b2 = Vec3::UnitY(), e3 = Vec3::UnitZ();
  // Sliding along the chord and spinning about the chord carry no fluid.
  EXPECT_EQ(FluidKineticEnergy(am, b2, e3, Vec3(4, 0, 0), Vec3(2, 0, 0)), 0.0);
  EXPECT_NEAR(FluidKineticEnergy(am, b2, e3, Vec3(4, 2, 0), Vec3(0, 0, 3)),
              0.5 * 3.0 * 4 + 0.5 * 0.5 * 9, 1e-12);
}

// Fossen's planar form in body axes (surge, sway, yaw), the independent
// reference: tau_A = -M_A nu_dot - C_A(nu) nu with M_A = diag(0, m2, m3) and
// C_A of Fossen (1994) for 3 DOF; nu = (u, v, r) relative to the fluid.
Vec3 FossenPlanarReaction(const AddedMass& am, const Vec3& nu,
                          const Vec3& nu_dot) {
  const Vec3 m_nu_dot(0.0, am.m2 * nu_dot[1], am.m3 * nu_dot[2]);
  const Vec3 c_nu(-am.m2 * nu[1] * nu[2], 0.0, am.m2 * nu[1] * nu[0]);
  return -m_nu_dot - c_nu;
}

TEST(AddedMassLaws, KirchhoffReactionIsFossensInBodyAxes) {
  // With the whole acceleration in place of its bias part, the law gives the
  // whole reaction; in body axes (surge, sway, yaw) it must be Fossen's
  // -M_A nu_dot - C_A(nu) nu, at any heading.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2, 2);
  const AddedMass am{1.7, 0.3};
  for (int k = 0; k < 50; ++k) {
    const double heading = kPi * u(rng);
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(heading, Vec3::UnitZ()).toRotationMatrix();
    const Vec3 nu(u(rng), u(rng), u(rng));      // surge, sway, yaw rate
    const Vec3 nu_dot(u(rng), u(rng), u(rng));  // their rates
    const Vec3 b2 = r.col(1), e3 = r.col(2);
    const Vec3 omega(0, 0, nu[2]);
    const Vec3 v_body(nu[0], nu[1], 0);
    // The world acceleration of the point: R (nu_dot + omega x nu).
    const Vec3 a = r * (Vec3(nu_dot[0], nu_dot[1], 0) + omega.cross(v_body));
    const Wrench w = AddedMassBiasWrench(am, b2, e3, r * v_body, omega,
                                         b2.dot(a), nu_dot[2]);
    const Vec3 force_body = r.transpose() * w.force;
    const Vec3 fossen = FossenPlanarReaction(am, nu, nu_dot);
    EXPECT_NEAR(force_body[0], fossen[0], 1e-12);
    EXPECT_NEAR(force_body[1], fossen[1], 1e-12);
    EXPECT_NEAR(force_body[2], 0.0, 1e-12);
    EXPECT_NEAR(w.moment[2], fossen[2], 1e-12);
  }
}

TEST(AddedMassLaws, SteadyTranslationFeelsOnlyTheMunkMoment) {
  // No acceleration, no rotation: no force; the moment -u x P turns the
  // plate broadside (d'Alembert: no drag in steady potential flow).
  const AddedMass am{2.0, 0.1};
  const double s = std::sin(0.3), c = std::cos(0.3);
  const Vec3 u(c, s, 0);  // at 0.3 rad to the chord b1 = x
  const Wrench w = AddedMassBiasWrench(am, Vec3::UnitY(), Vec3::UnitZ(), u,
                                       Vec3::Zero(), 0.0, 0.0);
  EXPECT_NEAR(w.force.norm(), 0.0, 1e-15);
  EXPECT_NEAR(w.moment[2], -am.m2 * c * s, 1e-15);
}

// The bias and acceleration parts together are the whole reaction, however
// the acceleration is split between them: a foil spinning at omega about e3
// with a constant midpoint velocity u, against -dP/dt and -dH/dt - u x P by
// central differences of P = m2 (b2.u) b2, H = m3 (e3.omega) e3.
TEST(AddedMassLaws, BiasAndAccelerationPartsMakeTheWholeReaction) {
  const AddedMass am{3.0, 0.5};
  const Vec3 e3 = Vec3::UnitZ(), u(0.7, -0.4, 0);
  const double w = 2.0, alpha = 0.8;  // spin rate, angular acceleration
  const auto b2_at = [&](double t) {
    const double th = w * t + 0.5 * alpha * t * t;
    return Vec3(-std::sin(th), std::cos(th), 0);
  };
  const auto impulse = [&](double t) {
    return Vec3(am.m2 * b2_at(t).dot(u) * b2_at(t));
  };
  const double h = 1e-5;
  const Vec3 p_dot = (impulse(h) - impulse(-h)) / (2 * h);
  for (double a_bias : {0.0, 0.3, -1.2}) {
    // The midpoint's acceleration is zero: a_bias + a_normal = 0.
    const Wrench bias =
        AddedMassBiasWrench(am, b2_at(0), e3, u, w * e3, a_bias, alpha - 0.5);
    const Wrench acc =
        AddedMassAccelerationWrench(am, b2_at(0), e3, -a_bias, 0.5);
    const Vec3 force = bias.force + acc.force;
    const Vec3 moment = bias.moment + acc.moment;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(force[i], -p_dot[i], 1e-8);
    const Vec3 expected = -am.m3 * alpha * e3 - u.cross(impulse(0));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(moment[i], expected[i], 1e-12);
  }
}

}  // namespace
}  // namespace finwing::laws
