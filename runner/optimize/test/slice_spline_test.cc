// The spline across slices and the best morphology (Sec. 4.3) on data with
// a known optimum: cubics are reproduced exactly; a smooth cost's minimum
// is within the spline's error bounds; a synthetic beta_f sweep whose slice
// optima are known in closed form gives the known best beta_f.
#include <gtest/gtest.h>

#include <cmath>

#include "plugins/config/config.h"
#include "runner/optimize/morphology_optimum.h"
#include "runner/optimize/slice_spline.h"
#include "runner/optimize/test/linspace.h"

namespace finwing::optimize {
namespace {

std::vector<double> Map(const std::vector<double>& x, double (*f)(double)) {
  std::vector<double> y;
  for (double v : x) y.push_back(f(v));
  return y;
}

// (s - 0.3)^2 (s + 1): S' = (s - 0.3)(3 s + 1.7), minimum 0 at s = 0.3.
double Cubic(double s) { return (s - 0.3) * (s - 0.3) * (s + 1); }

TEST(CubicSpline, ReproducesACubicAndItsMinimumExactly) {
  for (const auto& x : {Linspace(0.1, 0.7, 7), Linspace(0, 1, 4),
                        std::vector<double>{0.0, 0.13, 0.2, 0.45, 0.5, 0.9}}) {
    const CubicSpline s(x, Map(x, Cubic));
    for (double t : Linspace(x.front(), x.back(), 37)) {
      EXPECT_NEAR(s(t), Cubic(t), 1e-13) << t;
      EXPECT_NEAR(s.Derivative(t), (t - 0.3) * (3 * t + 1.7), 1e-12) << t;
    }
    const SplineMinimum m = MinimumOf(s);
    EXPECT_NEAR(m.x, 0.3, 1e-12);
    EXPECT_NEAR(m.value, 0, 1e-13);
    EXPECT_FALSE(m.at_end);
  }
}

TEST(CubicSpline, ThreePointsAreTheParabolaTwoTheLine) {
  // y = 2 (s - 0.25)^2 + 1 through 3 unequally spaced points.
  const CubicSpline p({0.0, 0.1, 0.6}, {1.125, 1.045, 1.245});
  EXPECT_NEAR(p(0.4), 2 * 0.15 * 0.15 + 1, 1e-13);
  const SplineMinimum m = MinimumOf(p);
  EXPECT_NEAR(m.x, 0.25, 1e-13);
  EXPECT_NEAR(m.value, 1, 1e-13);
  const CubicSpline line({0.0, 1.0}, {3.0, 1.0});
  EXPECT_NEAR(line(0.25), 2.5, 1e-15);
  const SplineMinimum end = MinimumOf(line);
  EXPECT_TRUE(end.at_end);
  EXPECT_EQ(end.x, 1.0);
}

TEST(CubicSpline, MonotoneDataHaveTheirMinimumAtAnEnd) {
  const auto x = Linspace(0.1, 0.7, 7);
  const SplineMinimum m =
      MinimumOf(CubicSpline(x, Map(x, [](double s) { return std::exp(-s); })));
  EXPECT_TRUE(m.at_end);
  EXPECT_EQ(m.x, 0.7);
}

// cosh(4 (s - 0.43)) + 0.3 s: minimum at s* = 0.43 + asinh(-0.075) / 4.
double Smooth(double s) { return std::cosh(4 * (s - 0.43)) + 0.3 * s; }

TEST(CubicSpline, SmoothMinimumIsWithinTheSplinesErrorBounds) {
  // The complete cubic spline's bounds (Hall and Meyer 1976), which the
  // not-a-knot one must meet as well: |f - S| <= 5/384 M4 h^4,
  // |f' - S'| <= 1/24 M4 h^3, M4 = max |f^(4)| = 256 cosh(4 x 0.33) on
  // [0.1, 0.7]. The minimum's value is off by at most |f - S|, its location
  // by at most |f' - S'| / min f'' (f'' >= 16 there).
  const double s_star = 0.43 + std::asinh(-0.075) / 4;
  const double m4 = 256 * std::cosh(4 * 0.33);
  for (int n : {7, 13, 25, 49, 97}) {
    const auto x = Linspace(0.1, 0.7, n);
    const double h = 0.6 / (n - 1);
    const SplineMinimum m = MinimumOf(CubicSpline(x, Map(x, Smooth)));
    EXPECT_FALSE(m.at_end);
    EXPECT_LE(std::fabs(m.value - Smooth(s_star)),
              5.0 / 384 * m4 * std::pow(h, 4))
        << n;
    EXPECT_LE(std::fabs(m.x - s_star), m4 / 24 * std::pow(h, 3) / 16) << n;
  }
}

TEST(CubicSpline, BadPointsAreRefused) {
  EXPECT_THROW(CubicSpline({0.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(CubicSpline({0.0, 0.0}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(CubicSpline({0.0, 1.0}, {1.0, std::nan("")}),
               std::invalid_argument);
}

// A beta_f sweep with slice optima known in closed form: speed V = x y,
// J_E = x y^2 F(beta), J_SL = x. On the contour x y = v, J = v^2 F / x +
// gamma k1 x is least at x* = v sqrt(F / (gamma k1)), J*(beta) = 2 v
// sqrt(gamma k1 F(beta)); with F = 1 + 4 (beta - 0.42)^2 the best beta_f is
// 0.42 with J = 2 v sqrt(gamma k1).
Slice MorphologySlice(double beta, double (*f)(double), int n) {
  Slice s{{{"beta_f", beta}},
          {},
          Surface(Linspace(1, 10, n), Linspace(0.5, 5, n)),
          {}};
  std::vector<double> speed, energy, stroke;
  for (size_t j = 0; j < s.surface.ny(); ++j) {
    for (size_t i = 0; i < s.surface.nx(); ++i) {
      const double x = s.surface.x()[i], y = s.surface.y()[j];
      speed.push_back(x * y);
      energy.push_back(x * y * y * f(beta));
      stroke.push_back(x);
    }
  }
  s.surface.AddField("mean_speed_bl", speed);
  s.surface.AddField("cost_energy", energy);
  s.surface.AddField("stroke_length", stroke);
  return s;
}

double Bowl(double beta) { return 1 + 4 * (beta - 0.42) * (beta - 0.42); }

std::vector<Slice> MorphologySweep(double (*f)(double), int n) {
  std::vector<Slice> slices;
  for (double beta : Linspace(0.1, 0.7, 7)) {
    slices.push_back(MorphologySlice(beta, f, n));
  }
  return slices;
}

TEST(BestMorphology, FindsTheKnownBestBetaF) {
  const double k1 = 1;
  const std::vector<double> gammas{2, 4}, speeds{6, 8};
  const auto slices = MorphologySweep(Bowl, 61);
  const auto optima = OptimizeAll(slices, gammas, speeds, k1);
  const auto best = BestMorphology(slices, optima, "beta_f", gammas, speeds);
  ASSERT_EQ(best.size(), 4u);
  for (const auto& m : best) {
    ASSERT_TRUE(m.found);
    EXPECT_FALSE(m.at_end);
    EXPECT_EQ(m.slices.size(), 7u);
    for (const auto& p : m.slices) EXPECT_TRUE(p.used);
    const double j_star = 2 * m.speed_bl * std::sqrt(m.gamma * k1);
    // Each slice optimum is within 0.5 h^2 / 9 + 1e-3 of its J* (the
    // contour test's bound, h = 9/60); the spline through J*(beta) itself
    // is within 1e-3 of 0.42 (its O(h^3) error at h = 0.1, far below).
    EXPECT_NEAR(m.cost / j_star, 1, 0.5 * 0.15 * 0.15 / 9 + 1e-3);
    EXPECT_NEAR(m.value, 0.42, 0.01) << m.gamma << " " << m.speed_bl;
    // The gait there: x* = v sqrt(F / (gamma k1)), y* = v / x*.
    EXPECT_NEAR(m.amp_deg, m.speed_bl / std::sqrt(m.gamma * k1), 0.15);
    EXPECT_NEAR(m.omega_hz, std::sqrt(m.gamma * k1), 0.075);
  }
}

TEST(BestMorphology, AMissingSliceBreaksTheRunAndAnEndIsFlagged) {
  // Slice beta = 0.5 has failed everywhere: the run of usable slices around
  // the cheapest (0.4) is 0.1-0.4, whose end is then the best.
  auto slices = MorphologySweep(Bowl, 41);
  slices[4].surface.AddField("mean_speed_bl",
                             std::vector<double>(41 * 41, std::nan("")));
  const auto optima = OptimizeAll(slices, {4}, {8}, 1);
  const auto best = BestMorphology(slices, optima, "beta_f", {4}, {8});
  ASSERT_EQ(best.size(), 1u);
  const auto& m = best[0];
  EXPECT_FALSE(m.slices[4].found);
  for (size_t k = 0; k < 7; ++k) EXPECT_EQ(m.slices[k].used, k < 4) << k;
  ASSERT_TRUE(m.found);
  EXPECT_TRUE(m.at_end);
  EXPECT_NEAR(m.value, 0.4, 1e-12);
}

TEST(BestMorphology, AMonotoneCostEndsAtTheRangesEnd) {
  const auto slices = MorphologySweep(
      [](double beta) { return 1 + 4 * (beta - 0.9) * (beta - 0.9); }, 41);
  const auto optima = OptimizeAll(slices, {4}, {8}, 1);
  const auto m = BestMorphology(slices, optima, "beta_f", {4}, {8})[0];
  ASSERT_TRUE(m.found);
  EXPECT_TRUE(m.at_end);
  EXPECT_NEAR(m.value, 0.7, 1e-12);
}

TEST(BestMorphology, AnAxisThatIsNotSweptIsRefused) {
  const auto slices = MorphologySweep(Bowl, 11);
  try {
    BestMorphology(slices, {}, "l0", {1}, {1});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--morphology-axis: 'l0'"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("beta_f"), std::string::npos);
  }
}

}  // namespace
}  // namespace finwing::optimize
