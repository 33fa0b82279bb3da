// The finwing program: bad input gives one clear message and a non-zero
// exit; the bundled fish models are what the generator writes.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/finwing_process.h"

namespace {

using Result = finwing::testing::ProcessResult;

Result Finwing(const std::string& args) {
  return finwing::testing::RunFinwing(args);
}

const std::string kTuna = std::string(FINWING_MODELS_DIR) + "/tuna.xml";

void ExpectFails(const std::string& args,
                 const std::vector<std::string>& parts) {
  const Result r = Finwing(args);
  EXPECT_NE(r.status, 0) << args << "\n" << r.output;
  for (const auto& p : parts) {
    EXPECT_NE(r.output.find(p), std::string::npos)
        << args << "\n"
        << r.output << "\nlacks: " << p;
  }
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
}

TEST(Cli, HelpOnEverySubcommand) {
  const Result top = Finwing("--help");
  EXPECT_EQ(top.status, 0);
  for (const char* sub : {"run", "model", "validate", "bench", "phase-sweep"}) {
    EXPECT_NE(top.output.find(sub), std::string::npos) << sub;
    EXPECT_EQ(Finwing(std::string(sub) + " --help").status, 0) << sub;
  }
  EXPECT_EQ(Finwing("model fish --help").status, 0);
}

TEST(Cli, RunRejectsBadGaits) {
  ExpectFails("run " + kTuna + " --gait colour=red", {"'colour'", "unknown"});
  ExpectFails("run " + kTuna + " --gait omega_hz=-3",
              {"'omega_hz'", "(0, 1000]"});
  ExpectFails("run " + kTuna + " --gait amp_deg=-5", {"'amp_deg'", "[0, 180]"});
  ExpectFails("run " + kTuna + " --gait amp_deg=10,20,30",
              {"'amp_deg'", "expected 1 or 2 values"});
  ExpectFails("run " + kTuna + " --gait phase_deg=1,2,3",
              {"'phase_deg'", "expected 1, 1 (per fin) or 2"});
  ExpectFails("run " + kTuna + " --gait omega_hz", {"key=value"});
  ExpectFails(
      "run " + kTuna + " --duration 5",
      {"run: key 'average_from'", "averaging window", "key 'duration'"});
  ExpectFails(
      "run " + kTuna + " --duration 0",
      {"run: key 'duration': expected a number in (0, 86400] s, got 0"});
  ExpectFails("run /nonexistent.xml", {"/nonexistent.xml"});
}

TEST(Cli, ValidateAcceptsEveryBundledModel) {
  for (const auto& entry :
       std::filesystem::directory_iterator(FINWING_MODELS_DIR)) {
    if (entry.path().extension() != ".xml") continue;
    const Result r = Finwing("validate " + entry.path().string());
    EXPECT_EQ(r.status, 0) << entry.path() << "\n" << r.output;
  }
}

TEST(Cli, RunWritesSummaryAndTimeSeries) {
  const std::string dir = ::testing::TempDir() + "/finwing_run";
  const Result r = Finwing(
      "run " + kTuna + " --duration 3 --average-from 1 --quiet --out " + dir);
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"/timeseries.csv", "/summary.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + f)) << f;
  }
  std::FILE* f = std::fopen((dir + "/timeseries.csv").c_str(), "r");
  char header[512];
  ASSERT_TRUE(std::fgets(header, sizeof(header), f));
  std::fclose(f);
  EXPECT_EQ(std::string(header).rfind("t,x,y,theta", 0), 0u) << header;
}

}  // namespace
