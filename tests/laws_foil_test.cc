// The section force laws (3.15), (3.16), flat plate and Dickinson: formulas
// against hand-computed values, and their properties.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "plugins/laws/foil_laws.h"

namespace finwing::laws {
namespace {

constexpr double kPi = std::numbers::pi;
const Vec3 kE3 = Vec3::UnitZ();

FoilSection Allen(double cl, double cd, double cd_linear) {
  FoilSection s;
  s.rho = 1000;
  s.chord = 0.1;
  s.span = 1.0;
  s.cl = cl;
  s.cd = cd;
  s.cd_linear = cd_linear;
  return s;
}

Vec3 Chord(double angle) { return {std::cos(angle), std::sin(angle), 0}; }

TEST(AllenLaw, HandComputedValues) {
  // v_rel = (2, 0), b1 = (-cos 30, sin 30): leading edge up 30 deg into the
  // flow. (v x b1) = (0, 0, 2 sin 30) = (0,0,1); (0,0,1) x (2,0,0) = (0,2,0).
  // f_L = rho l / 2 * C_L * (0, 2, 0) = 1000 * 0.1 / 2 * 1.5 * 2 = 150 N.
  const Vec3 v(2, 0, 0);
  const Vec3 b1(-std::cos(kPi / 6), std::sin(kPi / 6), 0);
  const Vec3 lift = AllenLift(1000, 0.1, 1.5, v, b1);
  EXPECT_NEAR(lift.x(), 0.0, 1e-12);
  EXPECT_NEAR(lift.y(), 150.0, 1e-9);
  EXPECT_NEAR(lift.z(), 0.0, 1e-12);
  // f_D = 50 * (C_Dl v + C_D |v x b1| v) = 50 * (0.5 * 2 + 2 * 1 * 2) = 250 N
  // along +x.
  const Vec3 drag = AllenDrag(1000, 0.1, 2.0, 0.5, v, b1);
  EXPECT_NEAR(drag.x(), 250.0, 1e-9);
  EXPECT_NEAR(drag.y(), 0.0, 1e-12);
  // A second case: v_rel = (-3, 1), b1 = (1, 0) (the Table 3.2 foil, flow
  // from +x). v x b1 = (0, 0, -1); (0,0,-1) x (-3, 1, 0) = (1, 3, 0).
  // rho = 1, l = 1, C_L = 1.5: f_L = 0.75 * (1, 3, 0).
  const Vec3 v2(-3, 1, 0);
  const Vec3 l2 = AllenLift(1, 1, 1.5, v2, Vec3::UnitX());
  EXPECT_NEAR(l2.x(), 0.75, 1e-12);
  EXPECT_NEAR(l2.y(), 2.25, 1e-12);
  // f_D = 0.5 * (0.5 * v + 0.5 * 1 * v) = 0.5 v.
  const Vec3 d2 = AllenDrag(1, 1, 0.5, 0.5, v2, Vec3::UnitX());
  EXPECT_NEAR(d2.x(), -1.5, 1e-12);
  EXPECT_NEAR(d2.y(), 0.5, 1e-12);
}

TEST(AllenLaw, LiftPerpendicularWithMagnitude) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const FoilSection s = Allen(2.5, 1.0, 0.3);
  for (int k = 0; k < 200; ++k) {
    const Vec3 v(3 * u(rng), 3 * u(rng), 0);
    const Vec3 b1 = Chord(kPi * u(rng));
    const FoilForces f = ComputeFoilForces(s, v, b1, kE3);
    EXPECT_NEAR(f.lift.dot(v), 0.0, 1e-9 * (1 + f.lift.norm() * v.norm()));
    const double expected = 0.5 * s.rho * s.chord * s.span * s.cl *
                            v.squaredNorm() *
                            std::fabs(std::sin(AngleOfAttack(v, b1, kE3)));
    EXPECT_NEAR(f.lift.norm(), expected, 1e-9 * (1 + expected));
    // Drag parallel to the relative flow, same direction.
    EXPECT_NEAR(f.drag.cross(v).norm(), 0.0, 1e-9 * (1 + f.drag.norm()));
    EXPECT_GE(f.drag.dot(v), 0.0);
  }
}

TEST(AllenLaw, DragPowerNeverPositive) {
  // Power of the drag on a foil moving at v_qc through fluid at v_inf:
  // f_D . (v_qc - v_inf) = -f_D . v_rel <= 0, for every law.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (ForceLaw law :
       {ForceLaw::kAllen, ForceLaw::kFlatPlate, ForceLaw::kDickinson}) {
    FoilSection s = Allen(1.0, 2.0, 0.5);
    s.law = law;
    s.cd0 = 0.1;
    for (int k = 0; k < 200; ++k) {
      const Vec3 v_inf(u(rng), u(rng), 0);
      const Vec3 v_qc(2 * u(rng), 2 * u(rng), 0);
      const FoilForces f =
          ComputeFoilForces(s, v_inf - v_qc, Chord(kPi * u(rng)), kE3);
      EXPECT_LE(f.drag.dot(v_qc - v_inf), 1e-12);
    }
  }
}

TEST(AllenLaw, ZeroFlowZeroForce) {
  for (ForceLaw law :
       {ForceLaw::kAllen, ForceLaw::kFlatPlate, ForceLaw::kDickinson}) {
    FoilSection s = Allen(1.0, 2.0, 0.5);
    s.law = law;
    const FoilForces f = ComputeFoilForces(s, Vec3::Zero(), Chord(0.3), kE3);
    EXPECT_EQ(f.lift.norm(), 0.0);
    EXPECT_EQ(f.drag.norm(), 0.0);
    EXPECT_EQ(Circulation(s, Vec3::Zero(), Chord(0.3), kE3).norm(), 0.0);
  }
}

TEST(AllenLaw, LeadingEdgeUpGivesLiftUp) {
  // Flow towards +x; the leading edge faces -x and is tilted up by 10 deg.
  const Vec3 v(1, 0, 0);
  const double a = 10 * kPi / 180;
  const Vec3 b1(-std::cos(a), std::sin(a), 0);
  const FoilForces f = ComputeFoilForces(Allen(1, 0, 0), v, b1, kE3);
  EXPECT_GT(f.lift.y(), 0.0);
  EXPECT_NEAR(AngleOfAttack(v, b1, kE3), a, 1e-12);
  // Tilted down: lift down.
  const Vec3 b1_down(-std::cos(a), -std::sin(a), 0);
  EXPECT_LT(ComputeFoilForces(Allen(1, 0, 0), v, b1_down, kE3).lift.y(), 0.0);
}

TEST(AllenLaw, SpanScalesForcesAndSpanwiseFlowIgnored) {
  FoilSection s = Allen(1.2, 0.7, 0.2);
  const Vec3 v(1.0, -0.4, 0);
  const Vec3 b1 = Chord(2.5);
  const FoilForces one = ComputeFoilForces(s, v, b1, kE3);
  s.span = 0.25;
  const FoilForces quarter = ComputeFoilForces(s, v + Vec3(0, 0, 3), b1, kE3);
  EXPECT_NEAR((quarter.lift - 0.25 * one.lift).norm(), 0.0, 1e-12);
  EXPECT_NEAR((quarter.drag - 0.25 * one.drag).norm(), 0.0, 1e-12);
}

TEST(AllenLaw, CoefficientFormMatchesLiteralFormula) {
  // c_l = C_L sin(alpha) in the coefficient form reproduces (3.15).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const FoilSection s = Allen(1.7, 0.0, 0.0);
  for (int k = 0; k < 100; ++k) {
    const Vec3 v(u(rng), u(rng), 0);
    const Vec3 b1 = Chord(kPi * u(rng));
    const double alpha = AngleOfAttack(v, b1, kE3);
    const SectionCoefficients c = Coefficients(s, alpha);
    const Vec3 lift = 0.5 * s.rho * s.chord * v.squaredNorm() * c.cl *
                      kE3.cross(v.normalized());
    EXPECT_NEAR((lift - AllenLift(s.rho, s.chord, s.cl, v, b1)).norm(), 0.0,
                1e-9);
  }
}

TEST(ForceLaws, OddAndEvenUnderChordFlip) {
  const Vec3 v(1.3, 0.4, 0);
  const Vec3 b1 = Chord(2.7);
  FoilSection s = Allen(1.0, 1.0, 0.0);
  const FoilForces a = ComputeFoilForces(s, v, b1, kE3);
  const FoilForces a_flip = ComputeFoilForces(s, v, -b1, kE3);
  EXPECT_NEAR((a.lift + a_flip.lift).norm(), 0.0, 1e-12);  // odd
  EXPECT_GT(a.lift.norm(), 0.1);
  s.law = ForceLaw::kFlatPlate;
  s.cd0 = 0.05;
  const FoilForces p = ComputeFoilForces(s, v, b1, kE3);
  const FoilForces p_flip = ComputeFoilForces(s, v, -b1, kE3);
  EXPECT_NEAR((p.lift - p_flip.lift).norm(), 0.0, 1e-12);  // even
  EXPECT_NEAR((p.drag - p_flip.drag).norm(), 0.0, 1e-12);
  EXPECT_GT(p.lift.norm(), 0.1);
}

TEST(ForceLaws, DickinsonPublishedValues) {
  const SectionCoefficients c45 = DickinsonCoefficients(45 * kPi / 180);
  EXPECT_NEAR(c45.cl, 1.80, 0.01);
  EXPECT_NEAR(c45.cd, 1.70, 0.01);
  const SectionCoefficients c90 = DickinsonCoefficients(90 * kPi / 180);
  EXPECT_NEAR(c90.cl, 0.10, 0.01);
  EXPECT_NEAR(c90.cd, 3.46, 0.01);
  // Odd lift, even drag in alpha.
  const SectionCoefficients m30 = DickinsonCoefficients(-30 * kPi / 180);
  const SectionCoefficients p30 = DickinsonCoefficients(30 * kPi / 180);
  EXPECT_DOUBLE_EQ(m30.cl, -p30.cl);
  EXPECT_DOUBLE_EQ(m30.cd, p30.cd);
}

TEST(ForceLaws, CirculationIsLiftOverRhoSpeed) {
  // (3.17): |Gamma| = |f_L| / (rho |v| b), for every law.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (ForceLaw law :
       {ForceLaw::kAllen, ForceLaw::kFlatPlate, ForceLaw::kDickinson}) {
    FoilSection s = Allen(1.4, 1.0, 0.0);
    s.law = law;
    s.span = 0.3;
    for (int k = 0; k < 50; ++k) {
      const Vec3 v(u(rng), u(rng), 0);
      const Vec3 b1 = Chord(kPi * u(rng));
      const FoilForces f = ComputeFoilForces(s, v, b1, kE3);
      const Vec3 gamma = Circulation(s, v, b1, kE3);
      EXPECT_NEAR(gamma.norm(), f.lift.norm() / (s.rho * v.norm() * s.span),
                  1e-9);
      // (3.15) with (3.19): f_L = rho b Gamma x v_rel.
      EXPECT_NEAR((s.rho * s.span * gamma.cross(v) - f.lift).norm(), 0.0,
                  1e-8 * (1 + f.lift.norm()));
    }
  }
}

}  // namespace
}  // namespace finwing::laws
