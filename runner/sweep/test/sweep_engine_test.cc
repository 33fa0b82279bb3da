// The generic grid runner with a synthetic evaluator: identical files for any
// thread count, resume from a torn journal, refusal of another experiment's
// journal, failures recorded as rows.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "plugins/host/simulation.h"
#include "runner/sweep/grid_runner.h"
#include "runner/sweep/journal.h"

namespace finwing::sweep {
namespace {

namespace fs = std::filesystem;

class Synthetic : public PointEvaluator {
 public:
  explicit Synthetic(std::atomic<int>* calls) : calls_(calls) {}
  PointResult Evaluate(size_t index, const std::vector<double>& p) override {
    ++*calls_;
    if (index == 7) throw SimulationError("t = 1 s: the velocity diverged", 1);
    PointResult r;
    r.values = {std::sin(p[0]) * std::exp(p[1]), p[0] / 3.0};
    if (index == 11) {
      r.status = "not_steady";
      r.reason = "slow, with a comma";
    }
    return r;
  }

 private:
  std::atomic<int>* calls_;
};

Grid TestGrid() {
  return Grid(
      {Axis{"a", {0.1, 0.2, 0.3, 0.4, 0.5}, ""}, Axis{"b", {1, 2, 3, 4}, ""}});
}

std::string Dir(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() /
      ("finwing_engine_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p.string();
}

GridRunReport RunSweep(const std::string& dir, int threads,
                       std::atomic<int>* calls,
                       const std::string& fingerprint = "fp1") {
  GridRunOptions o;
  o.out_dir = dir;
  o.fingerprint = fingerprint;
  o.result_columns = {"f", "g"};
  o.threads = threads;
  o.progress = false;
  return RunGrid(
      TestGrid(), [calls] { return std::make_unique<Synthetic>(calls); }, o);
}

TEST(GridRunner, ThreadCountsGiveIdenticalFiles) {
  std::atomic<int> calls{0};
  const auto d1 = Dir("t1"), d2 = Dir("t2"), d4 = Dir("t4");
  RunSweep(d1, 1, &calls);
  RunSweep(d2, 2, &calls);
  RunSweep(d4, 4, &calls);
  const std::string csv = assets::ReadFile(d1 + "/grid.csv");
  EXPECT_EQ(csv, assets::ReadFile(d2 + "/grid.csv"));
  EXPECT_EQ(csv, assets::ReadFile(d4 + "/grid.csv"));
  EXPECT_NE(
      csv.find("\n7,0.2,4,nan,nan,diverged,t = 1 s: the velocity diverged"),
      std::string::npos)
      << csv;
  EXPECT_NE(csv.find("not_steady,\"slow, with a comma\""), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 21);
  for (const auto& d : {d1, d2, d4}) fs::remove_all(d);
}

TEST(GridRunner, ResumesFromATornJournalWithoutLossOrRepeats) {
  std::atomic<int> calls{0};
  const auto whole = Dir("whole"), cut = Dir("cut");
  RunSweep(whole, 2, &calls);
  RunSweep(cut, 1, &calls);
  // Keep the header and 8 points, and half of the 9th line (as SIGKILL
  // during a write would), then a line with a bad checksum.
  const std::string journal = assets::ReadFile(cut + "/journal.tsv");
  size_t pos = 0;
  for (int line = 0; line < 9; ++line) pos = journal.find('\n', pos) + 1;
  const size_t next = journal.find('\n', pos);
  std::string damaged = journal.substr(0, pos);
  std::string bad = journal.substr(pos, next - pos);
  bad[bad.size() - 3] ^= 1;  // checksum mismatch
  damaged += bad + "\n" + journal.substr(next + 1, 10);
  assets::WriteFileAtomically(cut + "/journal.tsv", damaged);
  fs::remove(cut + "/grid.csv");
  calls = 0;
  const auto report = RunSweep(cut, 2, &calls);
  EXPECT_EQ(report.resumed, 8u);
  EXPECT_EQ(report.evaluated, 12u);
  EXPECT_EQ(calls.load(), 12);
  EXPECT_EQ(assets::ReadFile(cut + "/grid.csv"),
            assets::ReadFile(whole + "/grid.csv"));
  // A finished sweep run again evaluates nothing.
  calls = 0;
  EXPECT_EQ(RunSweep(cut, 2, &calls).evaluated, 0u);
  EXPECT_EQ(calls.load(), 0);
  fs::remove_all(whole);
  fs::remove_all(cut);
}

// Raises SIGINT (Ctrl-C) while it evaluates point 2.
class Interrupting : public PointEvaluator {
 public:
  PointResult Evaluate(size_t index, const std::vector<double>&) override {
    if (index == 2) std::raise(SIGINT);
    PointResult r;
    r.values = {0, 0};
    return r;
  }
};

TEST(GridRunner, AnInterruptedRunSaysWhetherItCanBeResumed) {
  for (const bool temporary : {false, true}) {
    GridRunOptions o;
    o.out_dir = Dir(temporary ? "temporary" : "kept");
    o.out_is_temporary = temporary;
    o.fingerprint = "fp";
    o.result_columns = {"f", "g"};
    o.progress = false;
    std::string message;
    try {
      RunGrid(
          TestGrid(), [] { return std::make_unique<Interrupting>(); }, o);
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
    EXPECT_EQ(message.rfind("interrupted by SIGINT: ", 0), 0u) << message;
    EXPECT_NE(message.find(" of 20 points "), std::string::npos) << message;
    const std::string resume = "/journal.tsv; run the same command again";
    const std::string gone =
        "were finished in a temporary folder, which is removed; give an "
        "output folder (key 'out') for a run that can be resumed";
    EXPECT_EQ(message.find(temporary ? resume : gone), std::string::npos)
        << message;
    EXPECT_NE(message.find(temporary ? gone : resume), std::string::npos)
        << message;
    fs::remove_all(o.out_dir);
  }
}

TEST(GridRunner, RefusesAnEmptyOutputFolder) {
  std::atomic<int> calls{0};
  try {
    RunSweep("", 1, &calls);
    FAIL() << "ran into an empty output folder";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "key 'out': a folder is required (the journal and the results "
              "go there)");
  }
  EXPECT_EQ(calls.load(), 0);
}

TEST(GridRunner, RefusesTheJournalOfAnotherExperiment) {
  std::atomic<int> calls{0};
  const auto d = Dir("other");
  RunSweep(d, 1, &calls);
  const std::string before = assets::ReadFile(d + "/journal.tsv");
  EXPECT_THROW(RunSweep(d, 1, &calls, "fp2"), ConfigError);
  EXPECT_EQ(assets::ReadFile(d + "/journal.tsv"), before);
  fs::remove_all(d);
}

TEST(Journal, LinesRoundTripBitForBit) {
  GridRow row{42,
              {"ok", {0.1, 1.0 / 3, -2.5e-300, std::nan(""), INFINITY}, ""}};
  const std::string line = EncodeJournalLine(row);
  const auto back = DecodeJournalLine(line.substr(0, line.size() - 1), 5);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->index, 42u);
  for (int k : {0, 1, 2, 4})
    EXPECT_EQ(back->result.values[k], row.result.values[k]);
  EXPECT_TRUE(std::isnan(back->result.values[3]));
  EXPECT_FALSE(DecodeJournalLine(line.substr(0, line.size() - 2), 5));
  EXPECT_FALSE(DecodeJournalLine(line.substr(0, line.size() - 1), 4));
}

TEST(GridRunner, WorkerThreadsAreTheGivenCountOrOnePerCore) {
  EXPECT_EQ(WorkerThreads(3), 3);
  EXPECT_GE(WorkerThreads(0), 1);
}

}  // namespace
}  // namespace finwing::sweep
