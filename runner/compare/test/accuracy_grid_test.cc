// The acceptance rule of the comparison (compare.h, docs/analytic.md) at the
// four corners and the centre (20.5 Hz, 30 deg) of `finwing accuracy`'s
// App. D.2 grid, at mean strokes 0 and 5 deg, on both bundled tuna models,
// each run as the command runs it: 10 s, means over t >= 2 s, the plugin
// model at the time-step policy's step, two threads. The tolerances are the
// rule's, never loosened: a failing case is a finding.
#include <gtest/gtest.h>

#include <iostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "runner/compare/accuracy_grid.h"
#include "runner/compare/accuracy_outputs.h"
#include "tests/temp_dir.h"

namespace finwing {
namespace {

using compare::Tolerances;

class AccuracyGridTest : public test::TempDirTest {};

// Under the sanitizers (some 20 times slower) the fast corner alone, straight:
// the release build asserts every case.
std::vector<compare::AccuracyCase> CornersAndCentre() {
#ifdef FINWING_SANITIZE
  const std::vector<std::pair<double, double>> gaits = {{40, 55}};
  const std::vector<double> means = {0.0};
#else
  const std::vector<std::pair<double, double>> gaits = {
      {1, 5}, {1, 55}, {40, 5}, {40, 55}, {20.5, 30}};
  const std::vector<double> means = {0.0, 5.0};
#endif
  std::vector<compare::AccuracyCase> cases;
  for (const char* model : {"tuna", "tuna_appendix"}) {
    for (double mean : means) {
      for (const auto& [hz, deg] : gaits) {
        cases.push_back(compare::AppendixD2Case(model, hz, deg, mean));
      }
    }
  }
  return cases;
}

TEST(AccuracyRuleTest, NoseToleranceGrowsWithTheDistanceSwum) {
  EXPECT_EQ(Tolerances::PositionBl(0), 0.01);
  EXPECT_EQ(Tolerances::PositionBl(100), 0.01);
  EXPECT_DOUBLE_EQ(Tolerances::PositionBl(350), 0.035);
  const compare::Acceptance in = compare::Judge(0.99e-3, 0.034, 0.0099, 350);
  EXPECT_TRUE(in.agree());
  EXPECT_DOUBLE_EQ(in.position_tolerance_bl, 0.035);
  EXPECT_FALSE(compare::Judge(1e-3, 0, 0, 350).mean_speed);
  EXPECT_FALSE(compare::Judge(0, 0.036, 0, 350).position);
  EXPECT_FALSE(compare::Judge(0, 0, 0.01, 350).heading);
  EXPECT_FALSE(compare::Judge(0, 0.011, 0, 20).agree());
}

TEST(AccuracyDocsTest, ReplacesOnlyTheMarkedSection) {
  const std::string begin = compare::kAccuracyBegin;
  const std::string end = compare::kAccuracyEnd;
  const std::string text = "# A\n" + begin + "\nold\n" + end + "\ntail\n";
  EXPECT_EQ(compare::ReplaceMarkedSection(text, "new\n", "a.md"),
            "# A\n" + begin + "\nnew\n" + end + "\ntail\n");
  EXPECT_THROW(compare::ReplaceMarkedSection("# A\n", "", "a.md"), ConfigError);
  EXPECT_THROW(
      compare::ReplaceMarkedSection(end + "\n" + begin + "\n", "", "a.md"),
      ConfigError);
  EXPECT_THROW(compare::ReplaceMarkedSection(text + begin + "\n", "", "a.md"),
               ConfigError);
}

TEST_F(AccuracyGridTest, CornersAreCasesOfTheGrid) {
  std::set<std::string> grid;
  for (const auto& c : compare::AccuracyCases()) grid.insert(c.name);
  EXPECT_EQ(compare::AccuracyCases().size(), 404u);
  EXPECT_EQ(grid.size(), 404u);
  for (const auto& c : CornersAndCentre()) {
    EXPECT_EQ(grid.count(c.name), c.omega_hz == 20.5 ? 0u : 1u) << c.name;
  }
}

TEST_F(AccuracyGridTest, CornersAndCentreMeetTheRule) {
  compare::AccuracySettings s;
  s.cases = CornersAndCentre();
  s.threads = 2;
  s.out = dir_;
  s.progress = false;
  const compare::AccuracyRun run = compare::RunAccuracyGrid(s);
  ASSERT_EQ(run.rows.size(), s.cases.size());
  for (const auto& r : run.rows) {
    const std::string what = r.c.name + " (" + r.status + " " + r.reason +
                             "; step " + std::to_string(r.plugin_timestep) +
                             " s)";
    EXPECT_LT(r.mean_speed_rel_err, Tolerances::kMeanSpeedRel) << what;
    EXPECT_LT(r.max_heading_err_rad, Tolerances::kHeadingRad) << what;
    EXPECT_LT(r.max_position_err_bl, Tolerances::PositionBl(r.distance_swum_bl))
        << what;
    std::cout << "[accuracy] " << r.c.name << " mean_speed_rel_err "
              << r.mean_speed_rel_err << " max_heading_err_rad "
              << r.max_heading_err_rad << " max_position_err_bl "
              << r.max_position_err_bl << " tolerance "
              << Tolerances::PositionBl(r.distance_swum_bl) << " swum "
              << r.distance_swum_bl << " l0, step " << r.plugin_timestep
              << " s\n";
  }
  // A rerun reads every case back from the journal, bit for bit.
  const compare::AccuracyRun again = compare::RunAccuracyGrid(s);
  EXPECT_EQ(again.run.resumed, s.cases.size());
  EXPECT_EQ(again.run.evaluated, 0u);
  for (size_t k = 0; k < run.rows.size(); ++k) {
    EXPECT_EQ(again.rows[k].max_position_err_bl,
              run.rows[k].max_position_err_bl)
        << run.rows[k].c.name;
    EXPECT_EQ(again.rows[k].status, run.rows[k].status) << run.rows[k].c.name;
  }
}

}  // namespace
}  // namespace finwing
