// Downwash (3.19)-(3.21), (3.31): hand-computed values and properties.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plugins/laws/downwash.h"
#include "plugins/laws/foil_laws.h"

namespace finwing::laws {
namespace {

constexpr double kPi = std::numbers::pi;
const Vec3 kE3 = Vec3::UnitZ();

FoilSection Upstream() {
  FoilSection s;
  s.rho = 1000;
  s.chord = 0.8;
  s.span = 1;
  s.cl = 1;
  s.cd = 2;
  return s;
}

TEST(Downwash, Equation331HandComputed) {
  // Upstream foil: l = 0.8, C_L = 1, C_G = 1, v_rel = (1, 0), b1 = (-cos a,
  // sin a), a = 10 deg. Point 0.5 m behind: r = (0.5, 0, 0), b = 2 m.
  // (3.31): w = C_G C_L l / (2 pi |r|^2) cos(atan(2|r|/b)) r x (v x b1)
  //   v x b1 = (0, 0, sin a); r x (0,0,s) = (0, -0.5 s, 0)
  //   cos(atan(0.5)) = 2/sqrt(5)
  //   w_y = -0.8 / (2 pi 0.25) * 0.894427 * 0.5 sin(10 deg)
  const double a = 10 * kPi / 180;
  const Vec3 v(1, 0, 0);
  const Vec3 b1(-std::cos(a), std::sin(a), 0);
  const FoilSection s = Upstream();
  const Vec3 gamma = Circulation(s, v, b1, kE3);
  const Vec3 r(0.5, 0, 0);
  const double expected =
      -0.8 / (2 * kPi * 0.25) * (2 / std::sqrt(5.0)) * 0.5 * std::sin(a);
  const Vec3 w331 =
      InducedVelocity(r, gamma, 1.0, 2.0, DownwashForm::kEquation331);
  EXPECT_NEAR(w331.y(), expected, 1e-14);
  EXPECT_NEAR(w331.x(), 0.0, 1e-15);
  EXPECT_NEAR(w331.z(), 0.0, 1e-15);
  // (3.19)+(3.20) is half as strong.
  const Vec3 wk =
      InducedVelocity(r, gamma, 1.0, 2.0, DownwashForm::kKuttaBiotSavart);
  EXPECT_NEAR(wk.y(), 0.5 * expected, 1e-14);
  // An oblique case: r = (0.3, 0.4, 0), |r| = 0.5, C_G = 0.7, b = inf.
  // r x (0,0,s) = (0.4 s, -0.3 s, 0); w = 0.7 * 0.8 / (2 pi 0.25) * that.
  const Vec3 r2(0.3, 0.4, 0);
  const double k = 0.7 * 0.8 / (2 * kPi * 0.25) * std::sin(a);
  const Vec3 w2 = InducedVelocity(r2, gamma, 0.7, kInfiniteSpan,
                                  DownwashForm::kEquation331);
  EXPECT_NEAR(w2.x(), 0.4 * k, 1e-14);
  EXPECT_NEAR(w2.y(), -0.3 * k, 1e-14);
}

TEST(Downwash, InPlanePerpendicularAndOppositeToLiftBehind) {
  const FoilSection s = Upstream();
  for (double a_deg : {-20.0, -5.0, 5.0, 15.0, 30.0}) {
    const double a = a_deg * kPi / 180;
    const Vec3 v(1.5, 0, 0);
    const Vec3 b1(-std::cos(a), std::sin(a), 0);
    const FoilForces f = ComputeFoilForces(s, v, b1, kE3);
    const Vec3 gamma = Circulation(s, v, b1, kE3);
    for (const Vec3& r :
         {Vec3(0.4, 0, 0), Vec3(1.0, 0.1, 0), Vec3(0.7, -0.2, 0)}) {
      const Vec3 w =
          InducedVelocity(r, gamma, 1, 1.0, DownwashForm::kKuttaBiotSavart);
      EXPECT_NEAR(w.z(), 0.0, 1e-15);
      EXPECT_NEAR(w.dot(r), 0.0, 1e-14);
      if (r.y() == 0) {
        EXPECT_LT(w.dot(f.lift), 0.0);
      }
    }
  }
}

TEST(Downwash, TwoDimensionalDecayAndSpanLimit) {
  const Vec3 gamma(0, 0, 0.37);
  const Vec3 dir = Vec3(0.6, 0.8, 0);
  const Vec3 w1 = InducedVelocity(1.0 * dir, gamma, 1, kInfiniteSpan,
                                  DownwashForm::kKuttaBiotSavart);
  const Vec3 w3 = InducedVelocity(3.0 * dir, gamma, 1, kInfiniteSpan,
                                  DownwashForm::kKuttaBiotSavart);
  EXPECT_NEAR(w1.norm() / w3.norm(), 3.0, 1e-12);  // 1/|r| in 2-D (3.21)
  double previous_gap = 1e9;
  for (double b : {1.0, 10.0, 100.0, 1e4, 1e6}) {
    const Vec3 w =
        InducedVelocity(1.0 * dir, gamma, 1, b, DownwashForm::kKuttaBiotSavart);
    const double gap = (w - w1).norm();
    EXPECT_LT(gap, previous_gap);
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 1e-10);
  // Finite span only weakens it.
  EXPECT_LT(
      InducedVelocity(dir, gamma, 1, 0.5, DownwashForm::kEquation331).norm(),
      InducedVelocity(dir, gamma, 1, kInfiniteSpan, DownwashForm::kEquation331)
          .norm());
}

TEST(Downwash, ZeroCoefficientAndCoreGiveNothing) {
  const Vec3 gamma(0, 0, 1);
  EXPECT_EQ(InducedVelocity(Vec3(1, 0, 0), gamma, 0.0, 1.0,
                            DownwashForm::kEquation331)
                .norm(),
            0.0);
  EXPECT_EQ(
      InducedVelocity(Vec3::Zero(), gamma, 1.0, 1.0, DownwashForm::kEquation331)
          .norm(),
      0.0);
}

}  // namespace
}  // namespace finwing::laws
