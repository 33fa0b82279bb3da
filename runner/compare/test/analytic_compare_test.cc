// The plugin model against the analytic model over 10 s: L = 1, 2, 3; added
// mass and downwash off, each alone and both on; a slow, the default and a
// fast gait (5, 15 and 40 Hz: the sweeps' range); the tuna's text set and
// App. D.2's code set; plus a turning gait.
// The tolerances of docs/analytic.md, never loosened: a failure is a bug in one
// model.
#include <gtest/gtest.h>

#include "runner/analytic/test/analytic_fixtures.h"
#include "runner/compare/compare.h"

namespace finwing {
namespace {

struct Case {
  std::string set;  // text | appendix
  int links;
  bool added_mass;
  bool downwash;
  std::string gait_name;
};

std::string GaitKeys(const std::string& name, int links) {
  // Travelling wave along the pairs for L > 1 (successive peduncles 45 deg
  // apart), fins 90 deg ahead of their peduncles (Fig. 3.16).
  const std::string wave = links > 1 ? " wave_deg=45" : "";
  if (name == "slow") return "omega_hz=5 amp_deg=20 phase_deg=90" + wave;
  // The corner of App. D.2's grid, its fastest and largest stroke.
  if (name == "fast") return "omega_hz=40 amp_deg=55 phase_deg=90" + wave;
  if (name == "turning") {
    return "omega_hz=15 amp_deg=30 phase_deg=90 mean_deg=10" + wave;
  }
  return "omega_hz=15 amp_deg=30 phase_deg=90" + wave;
}

compare::CompareResult RunCase(const Case& c) {
  fish::Morphology m =
      testing::WithLinks(c.set == "appendix" ? fish::Morphology::AppendixSet()
                                             : fish::Morphology::TextSet(),
                         c.links);
  m.added_mass = c.added_mass;
  m.downwash = c.downwash;
  compare::FishSource fish;
  fish.morphology = m;
  fish.label = c.set + " L=" + std::to_string(c.links);
  fish.model_xml = testing::FishXml(m, GaitKeys(c.gait_name, c.links));
  fish.sim = Simulation::FromXml(fish.model_xml, fish.label);
  compare::CompareSettings s;
  s.duration = 10;
  s.average_from = 2;
  s.check_mass_matrix = false;  // analytic_mass_matrix_test
  // 1e-8 keeps the analytic model's own error two orders below the
  // tolerances (it moves the results by < 1e-6 l0) and the matrix quick.
  s.rtol = 1e-8;
  s.atol = 1e-9;
  return compare::Compare(fish, s);
}

void ExpectAgreement(const Case& c) {
  const compare::CompareResult r = RunCase(c);
  const std::string what = c.set + " L=" + std::to_string(c.links) +
                           " AM=" + std::to_string(c.added_mass) +
                           " DW=" + std::to_string(c.downwash) + " gait " +
                           c.gait_name + " (" + r.gait + "): " + r.verdict;
  // The fish does swim: the comparison is not of two fish at rest.
  EXPECT_GT(r.analytic.mean_speed, 0.02) << what;
  EXPECT_LT(r.mean_speed_rel_err, compare::Tolerances::kMeanSpeedRel) << what;
  EXPECT_LT(r.max_position_err_bl,
            compare::Tolerances::PositionBl(r.analytic.distance /
                                            r.plugin.body_length))
      << what;
  EXPECT_LT(r.max_heading_err_rad, compare::Tolerances::kHeadingRad) << what;
  std::cout << "[compare] " << what << " mean_speed_rel_err "
            << r.mean_speed_rel_err << " max_position_err_bl "
            << r.max_position_err_bl << " max_heading_err_rad "
            << r.max_heading_err_rad << "\n";
}

class CompareMatrixTest : public ::testing::TestWithParam<
                              std::tuple<std::string, int, int, std::string>> {
};

TEST_P(CompareMatrixTest, PluginAndAnalyticModelsAgree) {
  const auto [set, links, switches, gait] = GetParam();
  ExpectAgreement({set, links, (switches & 1) != 0, (switches & 2) != 0, gait});
}

// Under the sanitizers (each case some 20 times slower) the corners of the
// matrix, which run every code path: 3 links, everything on or off, the
// default gait (docs/quality.md).
#ifdef FINWING_SANITIZE
#define FINWING_LINKS 3
#define FINWING_SWITCHES 0, 3
#define FINWING_GAITS "default"
#else
#define FINWING_LINKS 1, 2, 3
#define FINWING_SWITCHES 0, 1, 2, 3
#define FINWING_GAITS "slow", "default", "fast"
#endif
INSTANTIATE_TEST_SUITE_P(Matrix, CompareMatrixTest,
                         ::testing::Combine(::testing::Values("text",
                                                              "appendix"),
                                            ::testing::Values(FINWING_LINKS),
                                            ::testing::Values(FINWING_SWITCHES),
                                            ::testing::Values(FINWING_GAITS)),
                         [](const auto& info) {
                           const int sw = std::get<2>(info.param);
                           return std::get<0>(info.param) + "_L" +
                                  std::to_string(std::get<1>(info.param)) +
                                  (sw & 1 ? "_AM" : "_noAM") +
                                  (sw & 2 ? "_DW" : "_noDW") + "_" +
                                  std::get<3>(info.param);
                         });

class TurningTest
    : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(TurningTest, TurningGaitAgrees) {
  const auto [set, links] = GetParam();
  ExpectAgreement({set, links, true, true, "turning"});
}

INSTANTIATE_TEST_SUITE_P(Turning, TurningTest,
                         ::testing::Combine(::testing::Values("text",
                                                              "appendix"),
                                            ::testing::Values(1, 2)),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_L" +
                                  std::to_string(std::get<1>(info.param));
                         });

TEST(CompareTest, AlternativeFormsAgree) {
  // Both models switch together to (3.31)'s downwash and the flat-plate
  // added mass (docs/physics.md).
  fish::Morphology m = testing::WithLinks(fish::Morphology::TextSet(), 2);
  m.downwash_form = "eq331";
  m.added_mass_form = "flat_plate";
  compare::FishSource fish;
  fish.morphology = m;
  fish.label = "alternative forms";
  fish.model_xml = testing::FishXml(m, GaitKeys("default", 2));
  fish.sim = Simulation::FromXml(fish.model_xml, fish.label);
  compare::CompareSettings s;
  s.duration = 10;
  s.average_from = 2;
  const compare::CompareResult r = compare::Compare(fish, s);
  EXPECT_TRUE(r.acceptance.agree()) << r.verdict;
  EXPECT_LT(r.mass_matrix_max_rel_err, 1e-9);
}

TEST(CompareTest, TurningGaitTurns) {
  const compare::CompareResult r = RunCase({"text", 1, true, true, "turning"});
  EXPECT_GT(std::fabs(r.analytic.turn_rate), 0.01);
}

}  // namespace
}  // namespace finwing
