// The steady-state stop and the time-step rule on a 4 x 4 subsample of the
// App. D.2 grid (1-40 Hz x 5-55 deg, AM and DW on), with the experiment's
// settings: the early stop gives the mean speeds of a reference run the
// dissertation's way (30 s, averages over the whole periods in t >= 10 s)
// with every time step halved within 0.1 %, and halving the steady runs'
// steps moves them by less than 0.1 %.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "runner/sweep/experiment.h"
#include "runner/sweep/fish_sweep.h"
#include "runner/sweep/grid_runner.h"

namespace finwing::sweep {
namespace {

namespace fs = std::filesystem;

// 4 of the 100 values of each axis: first 1 Hz / 5 deg, last 40 / 55. Under
// the sanitizers (some 20 times slower) the corners only.
#ifdef FINWING_SANITIZE
constexpr size_t kStride = 99;
#else
constexpr size_t kStride = 33;
#endif

Experiment Subsample() {
  Experiment e = LoadExperiment(std::string(FINWING_SOURCE_DIR) +
                                "/experiments/appendix_d2.toml");
  for (auto& axis : e.axes) {
    std::vector<double> subsample;
    for (size_t i = 0; i < axis.values.size(); i += kStride) {
      subsample.push_back(axis.values[i]);
    }
    axis.values = subsample;
  }
  return e;
}

// Mean speed of every point, by index.
std::vector<double> MeanSpeeds(const Experiment& e, const std::string& name) {
  const FishModels models(e);
  const fs::path dir = fs::temp_directory_path() /
                       ("finwing_steady_" + name + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::vector<double> speeds(models.grid().size(), std::nan(""));
  std::vector<std::string> status(models.grid().size());
  GridRunOptions o;
  o.out_dir = dir.string();
  o.fingerprint = models.Fingerprint();
  o.result_columns = models.columns();
  o.threads = 2;
  o.progress = false;
  int column = -1;
  for (size_t c = 0; c < models.columns().size(); ++c) {
    if (models.columns()[c] == "mean_speed") column = static_cast<int>(c);
  }
  o.on_point = [&](size_t index, const PointResult& r) {
    speeds[index] = r.values[column];
    status[index] = r.status;
  };
  RunGrid(
      models.grid(), [&] { return std::make_unique<FishEvaluator>(models); },
      o);
  fs::remove_all(dir);
  for (size_t i = 0; i < status.size(); ++i) {
    EXPECT_EQ(status[i], "ok") << name << " point " << i;
  }
  return speeds;
}

TEST(SteadyState, MatchesTheFixedHorizonAndTheTimeStepIsConverged) {
  Experiment steady = Subsample();
  ASSERT_EQ(steady.axes[0].values.back(), 40);
  ASSERT_EQ(steady.axes[1].values.back(), 55);
  Experiment halved = steady;
  halved.run.timestep_policy.divisor = 2;
  Experiment fixed = halved;
  fixed.run.fixed_horizon = true;
  const auto s = MeanSpeeds(steady, "steady");
  const auto f = MeanSpeeds(fixed, "fixed");
  const auto h = MeanSpeeds(halved, "halved");
  double worst_fixed = 0, worst_halved = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    worst_fixed = std::max(worst_fixed, std::fabs(s[i] / f[i] - 1));
    worst_halved = std::max(worst_halved, std::fabs(s[i] / h[i] - 1));
    EXPECT_LT(std::fabs(s[i] / f[i] - 1), 0.001) << "point " << i;
    EXPECT_LT(std::fabs(s[i] / h[i] - 1), 0.001) << "point " << i;
  }
  std::printf(
      "steady vs fixed horizon, halved dt: max |dU/U| = %.3g %%; steady, "
      "halved dt: %.3g %%\n",
      100 * worst_fixed, 100 * worst_halved);
}

}  // namespace
}  // namespace finwing::sweep
