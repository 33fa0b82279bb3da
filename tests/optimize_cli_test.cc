// `finwing optimize` on small real sweeps of the App. D.2 fish: the optimal
// turning gait of a turning sweep (Sec. 4.1.3), run again, turns at its
// contour's rate and costs what the contour said; runs that ended
// not_steady are kept in the surfaces, flagged in the optima and counted.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "tests/csv_rows.h"
#include "tests/finwing_process.h"
#include "tests/temp_dir.h"

namespace finwing {
namespace {

using Row = test::CsvRow;
using test::ReadCsvRows;

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

double Num(const Row& row, const std::string& key) {
  return std::stod(row.at(key));
}

// The App. D.2 fish with its tail bent by 20 deg (both mean stroke angles),
// on 2 Hz x 5 deg cells; `axes` the [[axis]] tables, `run` the [run] keys.
std::string Experiment(const std::string& axes, const std::string& run) {
  return "name = \"turning_small\"\n[model]\npreset = \"appendix\"\n"
         "[model.set]\nadded_mass = true\ndownwash = true\n"
         "[gait]\nphase_deg = 90\nmean_deg = 20\n" +
         axes + "[run]\n" + run;
}

std::string Axes(const std::string& omega, const std::string& amp) {
  return "[[axis]]\nkey = \"omega_hz\"\nvalues = \"" + omega +
         "\"\n[[axis]]\nkey = \"amp_deg\"\nvalues = \"" + amp + "\"\n";
}

std::string Text(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

class OptimizeCli : public test::TempDirTest {
 protected:
  // Sweeps `toml` into DIR/name; the grid.csv rows.
  std::vector<Row> Sweep(const std::string& name, const std::string& toml) {
    const std::string exp = dir_ + "/" + name + ".toml";
    std::ofstream(exp) << toml;
    const auto r = testing::RunFinwing("sweep " + exp + " --out " + dir_ + "/" +
                                       name + " --threads 2 --quiet");
    EXPECT_EQ(r.status, 0) << r.output;
    return ReadCsvRows(dir_ + "/" + name + "/grid.csv");
  }
};

TEST_F(OptimizeCli, TurningOptimumTurnsAtItsContoursRate) {
  const std::string run = "max_time = 30\ninitial_speed = 0.3\n";
  Sweep("turn", Experiment(Axes("1:21:11", "5:50:10"), run));
  const std::string out = dir_ + "/opt";
  const auto r =
      testing::RunFinwing("optimize " + dir_ +
                          "/turn --gamma 1,10 --speeds 1 --turn-rates "
                          "0.25,0.5 --out " +
                          out);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto turns = ReadCsvRows(out + "/turn_optimal.csv");
  const double k1 = ReadJson(out + "/turn_optimal.json")["k1"];
  int checked = 0;
  for (const auto& t : turns) {
    if (t.at("at_boundary") != "0") continue;
    // The optimal gait as a grid of one point, run as the sweep ran.
    const auto again = Sweep(
        "again" + std::to_string(checked),
        Experiment(Axes(Text(Num(t, "omega_hz")), Text(Num(t, "amp_deg"))),
                   run));
    ASSERT_EQ(again.size(), 1u);
    const Row& g = again[0];
    EXPECT_EQ(g.at("status"), "ok");
    const double target = Num(t, "turn_rate_target");
    // Linear interpolation on 2 Hz x 5 deg cells: the rerun turns at the
    // contour's rate within 1 % (0.3 % seen), in the direction the optimum
    // reported.
    EXPECT_NEAR(std::fabs(Num(g, "turn_rate")) / target, 1, 0.01)
        << t.at("gamma") << " " << target;
    EXPECT_GT(Num(g, "turn_rate") * Num(t, "turn_rate"), 0);
    // J_E and J_SL depend on the gait alone: the rerun's cost is the
    // interpolated one to the interpolation error of J_E = amp Omega^2
    // (2 %; 0.7 % seen).
    const double cost =
        Num(g, "cost_energy") + Num(t, "gamma") * k1 * Num(g, "stroke_length");
    EXPECT_NEAR(cost / Num(t, "cost"), 1, 0.02) << t.at("gamma");
    ++checked;
  }
  EXPECT_GE(checked, 3);
  const auto plot = testing::RunFinwing("plot " + out);
  ASSERT_EQ(plot.status, 0) << plot.output;
  for (const char* png : {"turn_contours.png", "turn_optimal_gaits.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/plots/" + png)) << png;
  }
}

TEST_F(OptimizeCli, NotSteadyRunsAreKeptFlaggedAndCounted) {
  // Runs of at most 2 s: many gaits do not settle (Definition 4.1).
  const auto rows =
      Sweep("short",
            "name = \"short\"\n[model]\npreset = \"appendix\"\n"
            "[gait]\nphase_deg = 90\nmean_deg = 0\n" +
                Axes("1:31:16", "5:55:10") + "[run]\nmax_time = 2\n");
  size_t not_steady = 0;
  for (const auto& row : rows) not_steady += row.at("status") == "not_steady";
  ASSERT_GT(not_steady, 10u);
  const std::string out = dir_ + "/opt";
  const auto r = testing::RunFinwing("optimize " + dir_ +
                                     "/short --gamma 1,10 --speeds "
                                     "0.5,1,2,5 --out " +
                                     out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("not_steady " + std::to_string(not_steady)),
            std::string::npos)
      << r.output;
  const auto fits = ReadJson(out + "/linear_fits.json");
  EXPECT_EQ(fits["status"]["not_steady"], not_steady);
  // The optima whose interpolation uses a not_steady run are flagged; they
  // are there at all only because such runs stay in the surfaces.
  size_t flagged = 0;
  for (const auto& o : ReadCsvRows(out + "/optimal.csv")) {
    flagged += o.at("not_steady") == "1";
  }
  EXPECT_GT(flagged, 0u);
  EXPECT_EQ(fits["optima"]["not_steady"], flagged);
  const auto plot = testing::RunFinwing("plot " + out);
  EXPECT_EQ(plot.status, 0) << plot.output;
}

}  // namespace
}  // namespace finwing
