// The finwing program: bad input gives one clear message and a non-zero
// exit; the bundled fish models are what the generator writes; SIGINT and
// SIGTERM stop a long run cleanly.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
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

// Starts `finwing run` on 1000 s of the tuna, sends `signal` after 1 s and
// expects it to exit within 5 s with 128 + signal, one message naming the
// signal and what it kept, and the time series from t = 0 up to the stop.
void ExpectRunStopsOn(int signal, const std::string& name) {
  namespace fs = std::filesystem;
  const std::string dir = ::testing::TempDir() + "/finwing_run_" + name;
  const std::string err = dir + ".err";
  fs::remove_all(dir);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (!std::freopen(err.c_str(), "w", stderr) ||
        !std::freopen("/dev/null", "w", stdout)) {
      _exit(126);
    }
    execl(FINWING_BIN, "finwing", "run", kTuna.c_str(), "--duration", "1000",
          "--quiet", "--out", dir.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::seconds(1));
  kill(pid, signal);
  const auto sent = std::chrono::steady_clock::now();
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() - sent > std::chrono::seconds(5)) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      FAIL() << "no exit within 5 s of " << name;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 128 + signal);
  std::ifstream err_file(err);
  std::stringstream message;
  message << err_file.rdbuf();
  EXPECT_NE(message.str().find(kTuna + ": " + name + " at t = "),
            std::string::npos)
      << message.str();
  EXPECT_NE(message.str().find("s of 1000 s; kept " + dir +
                               "/timeseries.csv up to then, no summary.json"),
            std::string::npos)
      << message.str();
  EXPECT_FALSE(fs::exists(dir + "/summary.json"));
  std::ifstream csv(dir + "/timeseries.csv");
  std::string line, last;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line.rfind("t,x,y,theta", 0), 0u) << line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line.rfind("0,", 0), 0u) << line;
  while (std::getline(csv, line)) last = line;
  const double t_last = std::stod(last);
  EXPECT_GT(t_last, 0.0);
  EXPECT_LT(t_last, 1000.0);
}

TEST(Cli, RunStopsCleanlyOnSigint) { ExpectRunStopsOn(SIGINT, "SIGINT"); }
TEST(Cli, RunStopsCleanlyOnSigterm) { ExpectRunStopsOn(SIGTERM, "SIGTERM"); }

}  // namespace
