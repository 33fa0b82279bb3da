// The phase sweep's value lists and one small sweep of the Table 3.2 foil.
#include "runner/run/phase_sweep.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "assets/output_file.h"
#include "plugins/config/config.h"

namespace finwing {
namespace {

TEST(PhaseSweepValues, RangeIncludesBothEnds) {
  EXPECT_EQ(run::ParseValueList("-180:180:5", "--phase-deg"),
            (std::vector<double>{-180, -90, 0, 90, 180}));
  EXPECT_EQ(run::ParseValueList("30:90:1", "--phase-deg"),
            std::vector<double>{30});
}

TEST(PhaseSweepValues, List) {
  EXPECT_EQ(run::ParseValueList("0, 45,90", "--phase-deg"),
            (std::vector<double>{0, 45, 90}));
}

TEST(PhaseSweepValues, RefusesBadText) {
  for (const char* text : {"0:90:0", "0:90:2.5", "a:b:3", "0deg,90", ","}) {
    EXPECT_THROW(run::ParseValueList(text, "--phase-deg"), ConfigError) << text;
  }
  try {
    run::ParseValueList("0:90:0", "--phase-deg");
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "--phase-deg: expected start:stop:count with count >= 1, got "
                 "'0:90:0'");
  }
}

TEST(PhaseSweep, WritesOneRowPerPhase) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("finwing_phase_sweep_test_" + std::to_string(getpid()));
  std::filesystem::remove_all(out);
  run::PhaseSweepSettings s;
  s.model = std::string(FINWING_MODELS_DIR) + "/foil_heave_pitch.xml";
  s.phases_deg = {-90, 90};
  s.periods = 1;
  s.out = out.string();
  s.plot = false;
  std::ostringstream report;
  run::RunPhaseSweep(s, report);
  const std::string csv = assets::ReadFile(s.out + "/phase_sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;
  EXPECT_EQ(csv.rfind("phi_deg,psi_deg,", 0), 0u);
  EXPECT_NE(report.str().find("phi = -90 deg: net impulse per period x "),
            std::string::npos);
  EXPECT_NE(report.str().find("wrote " + s.out + "/phase_sweep.csv\n"),
            std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out / "phase_sweep_impulses.csv"));
  EXPECT_TRUE(std::filesystem::exists(out / "phase_sweep.json"));
  std::filesystem::remove_all(out);
}

TEST(PhaseSweep, RefusesAJointTheServoDoesNotDrive) {
  run::PhaseSweepSettings s;
  s.model = std::string(FINWING_MODELS_DIR) + "/foil_heave_pitch.xml";
  s.joint = "no_such_joint";
  s.phases_deg = {0};
  s.out = (std::filesystem::temp_directory_path() /
           ("finwing_phase_sweep_refused_" + std::to_string(getpid())))
              .string();
  std::ostringstream report;
  EXPECT_THROW(run::RunPhaseSweep(s, report), ConfigError);
  EXPECT_FALSE(std::filesystem::exists(s.out));  // no folder left behind
}

}  // namespace
}  // namespace finwing
