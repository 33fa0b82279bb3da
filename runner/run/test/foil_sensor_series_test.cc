// The foil sensors' values as columns of a gait run's time series: read
// from the plugins' state at the sample times, with the sensor stage left
// out of the steps, so the motion is that of the same fish without sensors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "models/generator/fish_generator.h"
#include "plugins/foil_sensor/foil_sensor_plugin.h"
#include "runner/run/gait_run.h"

namespace finwing {
namespace {

struct Swum {
  run::TimeSeries series;
  run::RunSummary summary;
  std::vector<mjtNum> state;  // qpos, qvel at the end
};

Swum Swim(bool foil_sensors) {
  fish::FishModelOptions o;
  o.foil_sensors = foil_sensors;
  auto sim = Simulation::FromXml(fish::FishMjcf(fish::Morphology::TextSet(), o),
                                 "fish.xml");
  run::RunSettings s;
  s.duration = 2;
  s.average_from = 1;
  run::GaitRun run(*sim, s);
  Swum out;
  out.summary = run.Run();
  out.series = run.series();
  const mjModel* m = sim->model();
  const mjData* d = sim->data();
  out.state.assign(d->qpos, d->qpos + m->nq);
  out.state.insert(out.state.end(), d->qvel, d->qvel + m->nv);
  return out;
}

size_t Column(const run::TimeSeries& s, const std::string& name) {
  const auto it = std::find(s.columns.begin(), s.columns.end(), name);
  EXPECT_NE(it, s.columns.end()) << name;
  return static_cast<size_t>(it - s.columns.begin());
}

TEST(FoilSensorSeries, ColumnsWithoutChangingTheMotion) {
  const Swum with = Swim(true), without = Swim(false);
  // Bit for bit: the same steps, state and summary.
  ASSERT_EQ(with.state.size(), without.state.size());
  EXPECT_EQ(std::memcmp(with.state.data(), without.state.data(),
                        sizeof(mjtNum) * with.state.size()),
            0);
  EXPECT_EQ(with.summary.mean_power, without.summary.mean_power);
  EXPECT_EQ(with.summary.steps, without.summary.steps);
  const size_t dim = FoilSensorPlugin::kDim;
  ASSERT_EQ(with.series.columns.size(),
            without.series.columns.size() + 2 * dim);
  ASSERT_EQ(with.series.rows(), without.series.rows());
  for (size_t c = 0; c < without.series.columns.size(); ++c) {
    EXPECT_EQ(with.series.columns[c], without.series.columns[c]);
  }
  EXPECT_EQ(with.series.columns.back(), "fin1_forces_power");
  // The sensors' lift and drag are the foils' own columns.
  const run::TimeSeries& s = with.series;
  const size_t n = s.columns.size();
  for (const std::string foil : {"body", "fin1"}) {
    for (const std::string v : {"lift_x", "lift_y", "drag_x", "drag_y"}) {
      const size_t a = Column(s, foil + "_" + v);
      const size_t b = Column(s, foil + "_forces_" + v);
      for (size_t r = 0; r < s.rows(); ++r) {
        ASSERT_EQ(s.values[r * n + a], s.values[r * n + b]) << foil << v << r;
      }
    }
  }
  // The fluid power, sampled over [1, 2] s, is the servo's mean power
  // there, to the samples' quadrature (a sample per 1.67 ms).
  const size_t t = Column(s, "t");
  const size_t p_body = Column(s, "body_forces_power");
  const size_t p_fin = Column(s, "fin1_forces_power");
  double sum = 0;
  int count = 0;
  for (size_t r = 0; r < s.rows(); ++r) {
    const double time = s.values[r * n + t];
    if (time < with.summary.average_start || time >= with.summary.average_end) {
      continue;
    }
    sum += s.values[r * n + p_body] + s.values[r * n + p_fin];
    ++count;
  }
  ASSERT_GT(count, 100);
  EXPECT_NEAR(sum / count, with.summary.mean_power,
              0.02 * with.summary.mean_power);
}

}  // namespace
}  // namespace finwing
