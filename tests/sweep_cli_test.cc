// `finwing sweep / merge / optimize` end to end on the quick experiment:
// identical grid.csv for 1 and 2 threads, after SIGKILL and a rerun, with
// mpirun -n 3, and from shards merged; the optimal gaits of Sec. 4.2.2; bad
// input gives one clear message, a non-zero exit and overwrites nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "tests/csv_rows.h"

namespace {

namespace fs = std::filesystem;

const std::string kBin = FINWING_BIN;
const std::string kQuick =
    std::string(FINWING_SOURCE_DIR) + "/experiments/quick.toml";

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string Tmp(const std::string& name) {
  const fs::path p = fs::temp_directory_path() /
                     ("finwing_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p.string();
}

struct Result {
  int code;
  std::string output;
};

Result Sh(const std::string& command) {
  const std::string log = Tmp("log");
  const int status = std::system((command + " > " + log + " 2>&1").c_str());
  Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, Read(log)};
  fs::remove(log);
  return r;
}

// One sweep of the quick experiment per output folder, shared by the tests.
const std::string& Reference() {
  static const std::string dir = [] {
    std::string d = Tmp("ref");
    const auto r =
        Sh(kBin + " sweep " + kQuick + " --out " + d + " --threads 2 --quiet");
    EXPECT_EQ(r.code, 0) << r.output;
    return d;
  }();
  return dir;
}

TEST(SweepCli, OneAndTwoThreadsGiveIdenticalFiles) {
  const std::string one = Tmp("one");
  const auto r =
      Sh(kBin + " sweep " + kQuick + " --out " + one + " --threads 1 --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string csv = Read(Reference() + "/grid.csv");
  EXPECT_EQ(Read(one + "/grid.csv"), csv);
  // 160 points, every one a row, in grid order.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 161);
  EXPECT_NE(csv.find("index,omega_hz,amp_deg,phi0,mean_speed,mean_speed_bl,"
                     "turn_rate,cost_energy,stroke_length,strouhal,"
                     "strouhal_half_amplitude,mean_power"),
            std::string::npos);
  EXPECT_NE(Read(one + "/sweep.json").find("\"gaits_per_second\""),
            std::string::npos);
  fs::remove_all(one);
}

TEST(SweepCli, KilledPartWayAndRerunGivesTheSameGrid) {
  const std::string dir = Tmp("killed");
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(kBin.c_str(), kBin.c_str(), "sweep", kQuick.c_str(), "--out",
            dir.c_str(), "--threads", "2", "--quiet",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill once about a third of the points are in the journal.
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string j = Read(dir + "/journal.tsv");
    const size_t lines = std::count(j.begin(), j.end(), '\n');
    if (lines > 50) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before the kill";
  EXPECT_FALSE(fs::exists(dir + "/grid.csv"));
  const auto r =
      Sh(kBin + " sweep " + kQuick + " --out " + dir + " --threads 2 --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("from the journal"), std::string::npos);
  EXPECT_EQ(Read(dir + "/grid.csv"), Read(Reference() + "/grid.csv"));
  fs::remove_all(dir);
}

TEST(SweepCli, MpiRanksGiveTheSameRows) {
  if (Sh("command -v mpirun").code != 0) GTEST_SKIP() << "no mpirun";
  const std::string dir = Tmp("mpi");
  // Open MPI's runtime leaks at exit, also from the components it has
  // unloaded, which LeakSanitizer cannot name: no leak check in the ranks
  // (the sanitizer build; the other sweeps check the same code for leaks).
  const auto r =
      Sh("ASAN_OPTIONS=\"$ASAN_OPTIONS:detect_leaks=0\" mpirun "
         "--allow-run-as-root --oversubscribe -n 3 " +
         kBin + " sweep " + kQuick + " --out " + dir + " --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("2 worker ranks"), std::string::npos) << r.output;
  EXPECT_EQ(Read(dir + "/grid.csv"), Read(Reference() + "/grid.csv"));
  fs::remove_all(dir);
}

TEST(SweepCli, ShardsMergeIntoTheSameGrid) {
  const std::string a = Tmp("shard1"), b = Tmp("shard2"), m = Tmp("merged");
  for (const auto& [k, d] :
       {std::make_pair("1/2", a), std::make_pair("2/2", b)}) {
    const auto r = Sh(kBin + " sweep " + kQuick + " --out " + d + " --shard " +
                      k + " --threads 2 --quiet");
    ASSERT_EQ(r.code, 0) << r.output;
  }
  auto missing = Sh(kBin + " merge --out " + m + " " + a);
  EXPECT_NE(missing.code, 0);
  EXPECT_NE(missing.output.find("missing shards: 2/2"), std::string::npos)
      << missing.output;
  const auto r = Sh(kBin + " merge --out " + m + " " + b + " " + a);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(Read(m + "/grid.csv"), Read(Reference() + "/grid.csv"));
  for (const auto& d : {a, b, m}) fs::remove_all(d);
}

using finwing::test::ReadCsvRows;

TEST(OptimizeCli, OptimalGaitsFollowSection422) {
  const std::string out = Tmp("opt");
  const auto r = Sh(kBin + " optimize " + Reference() +
                    " --gamma 1,5,10,20 --speeds 1,2,5,10,15 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  std::map<double, std::map<double, std::pair<double, double>>>
      opt;  // g -> v -> (Hz, deg)
  for (const auto& row : ReadCsvRows(out + "/optimal.csv")) {
    if (row.at("at_boundary") != "0") continue;
    opt[std::stod(row.at("gamma"))][std::stod(row.at("speed_bl"))] = {
        std::stod(row.at("omega_hz")), std::stod(row.at("amp_deg"))};
  }
  ASSERT_EQ(opt.size(), 4u);
  // Optimal tail-beat rates grow with speed, for every gamma: from 2 BL/s
  // on at every step; the 1 BL/s optima sit near the small-amplitude edge
  // where the coarse grid (5.6 deg) leaves their rate a little uncertain, so
  // there only against the top speed.
  for (auto& [gamma, by_speed] : opt) {
    ASSERT_EQ(by_speed.size(), 5u) << "gamma " << gamma;
    double last = 0;
    for (const auto& [speed, gait] : by_speed) {
      if (speed < 2) continue;
      EXPECT_GT(gait.first, last) << "gamma " << gamma << " speed " << speed;
      last = gait.first;
    }
    EXPECT_GT(by_speed[15].first, by_speed[1].first + 2) << "gamma " << gamma;
  }
  // A larger gamma: smaller stroke amplitudes and higher rates (Sec. 4.2.2).
  for (double speed : {1.0, 2.0, 5.0, 10.0}) {
    double amp = 1e9, rate = 0;
    for (double gamma : {1.0, 5.0, 10.0, 20.0}) {
      EXPECT_LT(opt[gamma][speed].second, amp)
          << "gamma " << gamma << " speed " << speed;
      EXPECT_GT(opt[gamma][speed].first, rate)
          << "gamma " << gamma << " speed " << speed;
      amp = opt[gamma][speed].second;
      rate = opt[gamma][speed].first;
    }
  }
  const std::string fits = Read(out + "/linear_fits.json");
  EXPECT_NE(fits.find("\"k1\""), std::string::npos);
  EXPECT_NE(fits.find("\"r2\""), std::string::npos);
  fs::remove_all(out);
}

TEST(OptimizeCli, AdaptiveSearchFindsTheGridOptimumWithFewerRuns) {
  const std::string out = Tmp("adaptive");
  const auto r = Sh(kBin + " optimize " + Reference() +
                    " --gamma 1,10 --speeds 10 --adaptive --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rows = ReadCsvRows(out + "/adaptive.csv");
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) {
    EXPECT_LT(std::stoi(row.at("simulations")),
              std::stoi(row.at("grid_points")) / 2);
    // The same runs as the grid's, so the same contour and optimum.
    EXPECT_EQ(row.at("adaptive_omega_hz"), row.at("grid_omega_hz"));
    EXPECT_EQ(row.at("adaptive_amp_deg"), row.at("grid_amp_deg"));
  }
  fs::remove_all(out);
}

// Bad input: one message naming file and key, non-zero exit, and the files
// of an earlier sweep in the --out folder untouched.
void ExpectRefused(const std::string& toml, const std::string& fragment) {
  const std::string dir = Tmp("bad");
  fs::create_directories(dir);
  const std::string exp = dir + "/exp.toml";
  std::ofstream(exp) << toml;
  const std::string out = dir + "/out";
  fs::create_directories(out);
  std::ofstream(out + "/grid.csv") << "earlier results\n";
  const auto r = Sh(kBin + " sweep " + exp + " --out " + out + " --quiet");
  EXPECT_NE(r.code, 0) << toml;
  EXPECT_NE(r.output.find(fragment), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("exp.toml"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_EQ(Read(out + "/grid.csv"), "earlier results\n");
  EXPECT_FALSE(fs::exists(out + "/journal.tsv"));
  fs::remove_all(dir);
}

const char* kModel = "[model]\npreset = \"appendix\"\n";

TEST(SweepCli, BadInputIsRefusedClearly) {
  const std::string axis = "[[axis]]\nkey = \"omega_hz\"\nvalues = \"1:5:2\"\n";
  ExpectRefused(std::string(kModel) + axis + "[run]\nmax_tme = 3\n",
                "'run.max_tme': unknown key");
  ExpectRefused("colour = 1\n" + std::string(kModel) + axis,
                "'colour': unknown key");
  ExpectRefused(std::string(kModel) +
                    "[[axis]]\nkey = \"omega_hz\"\nvalues = \"5:5:4\"\n",
                "empty range");
  ExpectRefused(std::string(kModel) +
                    "[[axis]]\nkey = \"amp_deg\"\nvalues = \"5:55:0\"\n",
                "must be in [1,");
  ExpectRefused(
      std::string(kModel) + "[[axis]]\nkey = \"amp_deg\"\nvalues = []\n",
      "empty list");
  ExpectRefused(std::string(kModel) +
                    "[[axis]]\nkey = \"wingspan\"\nvalues = \"1:2:2\"\n",
                "axis 'wingspan': the model has no such key");
  ExpectRefused(std::string(kModel) +
                    "[[axis]]\nkey = \"amp_deg\"\nvalues = \"5:500:3\"\n",
                "amp_deg");
  ExpectRefused("[model]\nmorphology = \"no_such_fish.toml\"\n" + axis,
                "cannot read the file");
  ExpectRefused("[model]\nfile = \"no_such_model.xml\"\n" + axis,
                "cannot read the file");
  ExpectRefused(
      std::string(kModel) + axis + "[solver]\nintegrator = \"leapfrog\"\n",
      "expected one of {RK4, Euler}, got 'leapfrog'");
  ExpectRefused(std::string(kModel) + axis + "[run]\nmode = \"fast\"\n",
                "expected steady or fixed");
  // A missing experiment file.
  const auto r =
      Sh(kBin + " sweep /nonexistent/exp.toml --out " + Tmp("x") + " --quiet");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(
      r.output.find("/nonexistent/exp.toml: cannot read the experiment file"),
      std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(Tmp("x")));
}

TEST(SweepCli, AnotherExperimentsFolderIsRefused) {
  const std::string dir = Tmp("refuse");
  fs::copy(Reference(), dir);
  const std::string before = Read(dir + "/grid.csv");
  const auto r = Sh(kBin + " sweep " + kQuick + " --out " + dir +
                    " --fixed-horizon --quiet");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("another experiment or with other settings"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(Read(dir + "/grid.csv"), before);
  fs::remove_all(dir);
}

}  // namespace
