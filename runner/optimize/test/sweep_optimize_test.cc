// The contour optimizer on a synthetic grid with a known optimum.
// Speed V = x y (x: stroke amplitude, y: beat rate), J_E = x y^2, J_SL = x:
// on the contour x y = v, J = v^2 / x + gamma k1 x, minimal at
// x* = v / sqrt(gamma k1), y* = sqrt(gamma k1), J* = 2 v sqrt(gamma k1).
#include <gtest/gtest.h>

#include <cmath>

#include "plugins/config/config.h"
#include "runner/optimize/contour_optimum.h"
#include "runner/optimize/gait_study.h"
#include "runner/optimize/linear_fit.h"
#include "runner/optimize/study_tables.h"
#include "runner/optimize/surface.h"
#include "runner/optimize/test/linspace.h"

namespace finwing::optimize {
namespace {

Surface Synthetic(int nx, int ny) {
  Surface s(Linspace(1, 10, nx), Linspace(0.5, 5, ny));
  std::vector<double> speed, energy, stroke;
  for (size_t j = 0; j < s.ny(); ++j) {
    for (size_t i = 0; i < s.nx(); ++i) {
      const double x = s.x()[i], y = s.y()[j];
      speed.push_back(x * y);
      energy.push_back(x * y * y);
      stroke.push_back(x);
    }
  }
  s.AddField("mean_speed_bl", speed);
  s.AddField("cost_energy", energy);
  s.AddField("stroke_length", stroke);
  return s;
}

TEST(ContourOptimum, FindsTheKnownOptimumToInterpolationAccuracy) {
  const double k1 = 1;
  for (int n : {21, 41, 81}) {
    const Surface s = Synthetic(n, n);
    for (double gamma : {2.0, 4.0, 9.0}) {
      for (double v : {6.0, 8.0, 12.0}) {
        const double x_star = v / std::sqrt(gamma * k1);
        const double y_star = std::sqrt(gamma * k1);
        const double j_star = 2 * v * std::sqrt(gamma * k1);
        const auto o = OptimizeOnContour(s, {}, v, gamma, k1);
        ASSERT_TRUE(o.found);
        EXPECT_FALSE(o.at_boundary) << "gamma " << gamma << " v " << v;
        // Linear interpolation: the cost is off by O(h^2) (h the grid
        // spacing); at a minimum the cost is flat, so the position is off by
        // O(h): within one grid spacing.
        const double hx = 9.0 / (n - 1), hy = 4.5 / (n - 1);
        EXPECT_NEAR(o.x, x_star, hx) << n << " " << gamma << " " << v;
        EXPECT_NEAR(o.y, y_star, hy) << n << " " << gamma << " " << v;
        EXPECT_NEAR(o.cost / j_star, 1, 0.5 * hx * hx / 9 + 1e-3);
        EXPECT_NEAR(o.fields.at("mean_speed_bl"), v, 1e-9);
      }
    }
  }
}

TEST(ContourOptimum, AccuracyImprovesWithResolution) {
  const double gamma = 4, v = 8;
  const double err_coarse = std::fabs(
      OptimizeOnContour(Synthetic(11, 11), {}, v, gamma, 1).cost - 32);
  const double err_fine = std::fabs(
      OptimizeOnContour(Synthetic(81, 81), {}, v, gamma, 1).cost - 32);
  EXPECT_LT(err_fine, err_coarse / 10);
}

TEST(ContourOptimum, OptimumWhereTheContourLeavesTheGridIsFlagged) {
  // gamma = 0: J = v^2 / x falls along the contour towards x = 10, the
  // grid's edge, where the contour leaves the grid.
  const Surface s = Synthetic(41, 41);
  const auto o = OptimizeOnContour(s, {}, 8, 0, 1);
  ASSERT_TRUE(o.found);
  EXPECT_TRUE(o.at_boundary);
  EXPECT_NEAR(o.x, 10, 1e-9);
  // A large gamma pushes the optimum to the top edge (y* = 30 > 5).
  EXPECT_TRUE(OptimizeOnContour(s, {}, 8, 900, 1).at_boundary);
}

TEST(ContourOptimum, NoContourNoOptimum) {
  EXPECT_FALSE(OptimizeOnContour(Synthetic(21, 21), {}, 1000, 1, 1).found);
}

TEST(ContourOptimum, FailedRunsCutTheContourAndItsEndsAreFlagged) {
  Surface s = Synthetic(41, 41);
  // Fail the runs around the unconstrained optimum x* = 4, y* = 2 (v = 8).
  auto speed = s.Field("mean_speed_bl");
  for (size_t j = 0; j < s.ny(); ++j) {
    for (size_t i = 0; i < s.nx(); ++i) {
      if (std::fabs(s.x()[i] - 4) < 0.6 && std::fabs(s.y()[j] - 2) < 0.3) {
        speed[s.Node(i, j)] = std::nan("");
      }
    }
  }
  s.AddField("mean_speed_bl", speed);
  const auto o = OptimizeOnContour(s, {}, 8, 4, 1);
  ASSERT_TRUE(o.found);
  EXPECT_TRUE(o.at_boundary);
}

TEST(Surface, ContourPointsLieOnTheLevelSet) {
  const Surface s = Synthetic(31, 31);
  const auto lines = s.Contour("mean_speed_bl", 8);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(lines[0].closed);
  for (const auto& p : lines[0].points) {
    EXPECT_NEAR(s.At("mean_speed_bl", p), 8, 1e-9);
    EXPECT_NEAR(p.x * p.y, 8, 0.05);
  }
  EXPECT_NEAR(s.Interpolate("mean_speed_bl", 3, 2), 6, 0.02);
  EXPECT_TRUE(std::isnan(s.Interpolate("mean_speed_bl", 30, 2)));
}

TEST(ParetoFront, IsNonDominated) {
  const auto front = ParetoFront(Synthetic(41, 41), {}, 8);
  ASSERT_GT(front.size(), 3u);
  for (size_t k = 1; k < front.size(); ++k) {
    EXPECT_GT(front[k].cost_energy, front[k - 1].cost_energy);
    EXPECT_LT(front[k].stroke_length, front[k - 1].stroke_length);
  }
}

TEST(FitLine, ExactAndNoisyLines) {
  const auto exact = FitLine({1, 2, 3, 4}, {3, 5, 7, 9});
  EXPECT_NEAR(exact.slope, 2, 1e-12);
  EXPECT_NEAR(exact.intercept, 1, 1e-12);
  EXPECT_NEAR(exact.r2, 1, 1e-12);
  const auto noisy = FitLine({1, 2, 3, 4}, {1, 3, 2, 4});
  EXPECT_LT(noisy.r2, 0.9);
  EXPECT_TRUE(std::isnan(FitLine({1}, {2}).r2));
}

// The report says where R^2 is undefined instead of printing nan, and flags
// amplitude limits of the law (4.10) that lie outside the swept amplitudes.
TEST(LawReport, UndefinedR2AndExtrapolatedLimitsAreSaidSo) {
  EXPECT_EQ(R2Text(FitLine({1}, {2})), "n/a (1 point)");
  EXPECT_EQ(R2Text(FitLine({}, {})), "n/a (0 points)");
  EXPECT_EQ(R2Text(FitLine({2, 2}, {1, 3})), "n/a (all at one speed)");
  EXPECT_EQ(R2Text(FitLine({1, 2, 3, 4}, {3, 5, 7, 9})), "1");
  GaitLaw law;
  law.amp_low_deg = law.amp_high_deg = std::nan("");
  EXPECT_EQ(AmplitudeLimitsText(law, 10, 55), "amp low/high = n/a (no fit)");
  law.amp_low_deg = 20;
  law.amp_high_deg = 40;
  EXPECT_EQ(AmplitudeLimitsText(law, 10, 55), "amp low/high = 20/40 deg");
  law.amp_high_deg = 178;
  EXPECT_EQ(AmplitudeLimitsText(law, 10, 55),
            "amp low/high = 20/178 deg (extrapolated past the grid's amp_deg "
            "10-55: not gaits the sweep ran)");
}

// --gamma and --speeds: the axis forms, every value checked.
std::string ListError(std::vector<double> (*parse)(const std::string&),
                      const std::string& text) {
  try {
    parse(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(OptimizeOptions, WeightsAndSpeedsAreCheckedPerValue) {
  EXPECT_EQ(ParseGammas("0:10:3"), (std::vector<double>{0, 5, 10}));
  EXPECT_EQ(ListError(ParseGammas, "0,-1"),
            "--gamma: weights must be >= 0, got -1");
  EXPECT_EQ(ParseContourSpeeds("1,2"), (std::vector<double>{1, 2}));
  EXPECT_EQ(ListError(ParseContourSpeeds, "0,1"),
            "--speeds: speeds must be > 0 BL/s, got 0");
  EXPECT_NE(ListError(ParseContourSpeeds, "1BL/s").find("--speeds"),
            std::string::npos);
}

}  // namespace
}  // namespace finwing::optimize
