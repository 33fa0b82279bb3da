// Turn-rate contours, not_steady runs and the speed metric on synthetic
// grid tables with known fields, and `finwing optimize`'s files from a
// synthetic sweep folder.
//
// Turn rate R = -x^2 y (x: stroke amplitude, y: beat rate), J_E = x y^2,
// J_SL = x: on the contour |R| = r, y = r / x^2 and J = r^2 / x^3 +
// gamma k1 x, least at x* = (3 r^2 / (gamma k1))^(1/4), y* = r / x*^2,
// J* = (4/3) gamma k1 x*.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "plugins/config/config.h"
#include "runner/optimize/gait_study.h"
#include "runner/optimize/study_tables.h"
#include "runner/optimize/test/linspace.h"
#include "runner/optimize/turn_optimization.h"

namespace finwing::optimize {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kColumns = {
    "index",         "beta_f",        "omega_hz",  "amp_deg",
    "mean_speed",    "mean_speed_bl", "turn_rate", "cost_energy",
    "stroke_length", "progress_speed"};

// A table over beta_f x omega_hz x amp_deg: speed V = x y (l0 = 0.5 m),
// progress speed V / 2, R = -x^2 y, J_E = x y^2 F(beta), J_SL = x, with
// F = 1 + 4 (beta - 0.42)^2.
GridTable Table(const std::vector<double>& betas, int n) {
  GridTable t;
  t.dir = "synthetic";
  t.axes = {"beta_f", "omega_hz", "amp_deg"};
  t.columns = kColumns;
  for (double beta : betas) {
    const double f = 1 + 4 * (beta - 0.42) * (beta - 0.42);
    for (double y : Linspace(0.2, 4, n)) {
      for (double x : Linspace(1, 6, n)) {
        const double v = x * y;
        t.rows.push_back({static_cast<double>(t.rows.size()), beta, y, x,
                          0.5 * v, v, -x * x * y, x * y * y * f, x, 0.25 * v});
        t.status.push_back("ok");
      }
    }
  }
  return t;
}

// The row of slice beta nearest (x, y).
size_t RowAt(const GridTable& t, double x, double y, double beta = 0.42) {
  size_t best = 0;
  double d = INFINITY;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r][1] != beta) continue;
    const double e = std::hypot(t.rows[r][3] - x, t.rows[r][2] - y);
    if (e < d) {
      d = e;
      best = r;
    }
  }
  return best;
}

TEST(TurnContours, FindTheKnownTurningOptimum) {
  // (r, gamma k1): x* = 2, 3, 2^(5/4); y* = 1, 1, 2.
  for (const auto& [r, gk] :
       std::vector<std::pair<double, double>>{{4, 3}, {9, 3}, {16, 12}}) {
    const double x_star = std::pow(3 * r * r / gk, 0.25);
    const double y_star = r / (x_star * x_star);
    const double j_star = 4.0 / 3 * gk * x_star;
    std::vector<double> errors;
    for (int n : {26, 51, 101}) {
      const auto slices = MakeSlices(Table({0.42}, n));  // F = 1
      const auto turns =
          OptimizeTurns(slices, {gk}, {r}, 1, SpeedMetric::kMeanNose);
      ASSERT_EQ(turns.size(), 1u);
      const auto& g = turns[0].gait;
      const double hx = 5.0 / (n - 1), hy = 3.8 / (n - 1);
      EXPECT_FALSE(g.optimum.at_boundary);
      EXPECT_FALSE(g.not_steady);
      // The cost is flat at the optimum: its position within a grid cell.
      EXPECT_NEAR(g.amp_deg, x_star, hx) << r << " " << n;
      EXPECT_NEAR(g.omega_hz, y_star, hy) << r << " " << n;
      // On the contour; R < 0 everywhere, so the signed R is -r.
      EXPECT_NEAR(g.optimum.fields.at(kTurnRateAbs), r, 1e-9);
      EXPECT_NEAR(g.turn_rate, -r, 1e-9);
      EXPECT_NEAR(g.speed_bl, g.amp_deg * g.omega_hz, 0.02 * g.speed_bl);
      errors.push_back(std::fabs(g.cost / j_star - 1));
    }
    // Linear interpolation: the cost error is O(h^2), 1 % at 51 x 51.
    EXPECT_LT(errors[1], 0.01) << r;
    EXPECT_LT(errors[2], errors[0] / 4) << r;
  }
}

TEST(TurnContours, AreWrittenWithTheirTargetAndTheBestSlice) {
  const auto slices = MakeSlices(Table({0.3, 0.42, 0.6}, 31));
  const auto turns =
      OptimizeTurns(slices, {3}, {4, 200}, 1, SpeedMetric::kMeanNose);
  ASSERT_EQ(turns.size(), 3u);  // |R| <= 144 on the grid: no 200 contour
  const std::string csv = TurnCsv(slices, turns);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "beta_f,gamma,turn_rate_target,speed_bl," + GaitHeader());
  const auto j = TurnJson(slices, {3}, {4, 200}, turns);
  EXPECT_EQ(j["optima"]["requested"], 6);
  EXPECT_EQ(j["optima"]["found"], 3);
  ASSERT_EQ(j["best"].size(), 1u);
  // The cost J_E scales with F(beta): least at beta_f = 0.42.
  EXPECT_EQ(j["best"][0]["slice"]["beta_f"], 0.42);
  EXPECT_EQ(j["best"][0]["turn_rate_target"], 4);
}

TEST(NotSteady, RunsAreKeptFlaggedAndCountedDivergedOnesLeftOut) {
  GridTable t = Table({0.42}, 21);
  // Speed contour v = 8 at gamma k1 = 4: x* = 4, y* = 2 (the speed test).
  const size_t near = RowAt(t, 4, 2);
  const size_t far = RowAt(t, 1, 0.2);
  t.status[near] = "not_steady";
  t.status[far] = "diverged";
  const auto slices = MakeSlices(t);
  const Surface& s = slices[0].surface;
  EXPECT_EQ(slices[0].status.at("ok"), 21u * 21 - 2);
  EXPECT_EQ(slices[0].status.at("not_steady"), 1u);
  EXPECT_EQ(slices[0].status.at("diverged"), 1u);
  const auto node = [&](size_t r) {
    const auto i = std::find(s.x().begin(), s.x().end(), t.rows[r][3]);
    const auto j = std::find(s.y().begin(), s.y().end(), t.rows[r][2]);
    return s.Node(i - s.x().begin(), j - s.y().begin());
  };
  EXPECT_EQ(s.Field("mean_speed_bl")[node(near)], t.rows[near][5]);
  EXPECT_EQ(s.Field(kNotSteady)[node(near)], 1.0);
  EXPECT_TRUE(std::isnan(s.Field("mean_speed_bl")[node(far)]));
  const auto optima = OptimizeAll(slices, {4}, {8}, 1);
  ASSERT_EQ(optima.size(), 1u);
  EXPECT_TRUE(optima[0].not_steady);
  EXPECT_EQ(NotSteadyCount(optima), 1u);
  const std::string csv = OptimalCsv(slices, optima);
  const std::string row = csv.substr(csv.find('\n') + 1);
  EXPECT_EQ(row.substr(row.rfind(',')), ",1\n") << csv;
  // Away from the not_steady run, an optimum is not flagged.
  EXPECT_FALSE(OptimizeAll(slices, {4}, {3}, 1)[0].not_steady);
  EXPECT_EQ(StatusCounts(slices)["not_steady"], 1);
}

TEST(SpeedMetric, ProgressContoursFollowTheProgressSpeed) {
  // progress speed = mean speed / 2: the progress contour v is the mean
  // speed contour 2 v, with the same optimum.
  const auto slices = MakeSlices(Table({0.42}, 31));
  const auto mean = OptimizeAll(slices, {4}, {8}, 1, SpeedMetric::kMeanNose);
  const auto progress =
      OptimizeAll(slices, {4}, {4}, 1, SpeedMetric::kProgress);
  ASSERT_EQ(mean.size(), 1u);
  ASSERT_EQ(progress.size(), 1u);
  EXPECT_NEAR(progress[0].amp_deg, mean[0].amp_deg, 1e-9);
  EXPECT_NEAR(progress[0].omega_hz, mean[0].omega_hz, 1e-9);
  EXPECT_NEAR(progress[0].progress_speed, 4 * 0.5, 1e-9);  // l0 = 0.5 m
  EXPECT_EQ(ParseSpeedMetric("progress"), SpeedMetric::kProgress);
  EXPECT_THROW(ParseSpeedMetric("nose"), ConfigError);
  EXPECT_THROW(ParseTurnRates("0,1"), ConfigError);
}

// The synthetic table as a sweep folder.
std::string WriteSweep(const GridTable& t) {
  const fs::path dir = fs::temp_directory_path() /
                       ("finwing_turn_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream csv(dir / "grid.csv");
  for (const auto& c : t.columns) csv << c << ",";
  csv << "status,reason\n";
  for (size_t r = 0; r < t.rows.size(); ++r) {
    for (double v : t.rows[r]) csv << v << ",";
    csv << t.status[r] << ",\n";
  }
  nlohmann::json meta;
  meta["experiment"] = {{"file", "synthetic.toml"}};
  for (const auto& a : t.axes) meta["axes"].push_back({{"key", a}});
  std::ofstream(dir / "sweep.json") << meta.dump();
  return dir.string();
}

TEST(GaitStudy, WritesTurnAndMorphologyFilesAndCounts) {
  GridTable t = Table(Linspace(0.1, 0.7, 7), 21);
  // At the optimum of slice 0.4 (v = 8, gamma k1 = 4: x* = 4, y* = 2).
  t.status[RowAt(t, 4, 2, Linspace(0.1, 0.7, 7)[5 - 2])] = "not_steady";
  t.status[t.rows.size() - 1] = "diverged";
  GaitStudySettings s;
  s.sweep = WriteSweep(t);
  s.out = s.sweep + "/opt";
  s.gammas = {4};
  s.speeds_bl = {8};
  s.turn_rates = {4};
  s.k1 = 1;
  std::ostringstream report;
  RunGaitStudy(s, report);
  for (const char* f :
       {"optimal.csv", "pareto.csv", "linear_fits.json", "turn_optimal.csv",
        "turn_optimal.json", "morphology.csv", "morphology.json"}) {
    EXPECT_TRUE(fs::exists(s.out + "/" + f)) << f;
  }
  std::ifstream in(s.out + "/linear_fits.json");
  const auto fits = nlohmann::json::parse(in);
  EXPECT_EQ(fits["status"]["not_steady"], 1);
  EXPECT_EQ(fits["status"]["diverged"], 1);
  EXPECT_EQ(fits["speed_metric"], "mean_nose");
  EXPECT_GE(fits["optima"]["not_steady"], 1);
  std::ifstream mj(s.out + "/morphology.json");
  const auto morph = nlohmann::json::parse(mj);
  ASSERT_EQ(morph["results"].size(), 1u);
  EXPECT_NEAR(morph["results"][0]["value"].get<double>(), 0.42, 0.01);
  EXPECT_NE(report.str().find("not_steady 1"), std::string::npos)
      << report.str();
  EXPECT_NE(report.str().find("diverged 1"), std::string::npos);
  fs::remove_all(s.sweep);
}

}  // namespace
}  // namespace finwing::optimize
