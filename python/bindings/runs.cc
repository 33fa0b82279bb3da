// finwing.run and finwing.compare: one gait run of a model (runner/run) and
// the plugin model against the analytic one (runner/compare), returned as
// the JSON of summary.json / compare.json and NumPy tables. The GIL is
// released while they simulate; SIGINT and SIGTERM stop them after the step
// in hand (module.cc hands the signal on to Python).
#include <nanobind/nanobind.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "assets/interrupt.h"
#include "plugins/host/simulation.h"
#include "python/bindings/bindings.h"
#include "runner/compare/compare.h"
#include "runner/compare/compare_outputs.h"
#include "runner/output/progress.h"
#include "runner/run/gait_run.h"
#include "runner/run/run_output.h"

namespace nb = nanobind;

namespace finwing::python {
namespace {

using Pairs = std::map<std::string, std::string>;

// `model` is a file, or MJCF text when `xml` is true, whose meshes are
// relative to `base_dir`.
nb::tuple RunModel(const std::string& model, bool xml,
                   const std::string& base_dir,
                   const run::RunSettings& settings, bool progress) {
  std::string summary, gait;
  run::TimeSeries series;
  {
    nb::gil_scoped_release unlocked;
    assets::InterruptScope interrupt_scope;
    auto sim = xml ? Simulation::FromXml(model, "<string>", base_dir)
                   : Simulation::Load(model);
    run::GaitRun run(*sim, settings);
    output::ProgressBar bar("run", settings.duration, "sim s", progress);
    const run::RunSummary s = run.Run(&bar);
    summary = run::SummaryJson(s).dump();
    gait =
        run.servo() ? run.servo()->gait().ToString(run.servo()->layout()) : "";
    series = run.series();
  }
  const size_t columns = series.columns.size();
  return nb::make_tuple(summary, gait, series.columns,
                        TableArray(std::move(series.values), columns));
}

// `keys` are run::RunKeys()'s.
nb::tuple Run(const std::string& model, bool xml, const std::string& base_dir,
              const Pairs& gait, const Pairs& keys, bool progress) {
  run::RunSettings settings;
  run::RunKeys().Read(keys, &settings);
  settings.gait = gait;
  settings.interruptible = true;
  return RunModel(model, xml, base_dir, settings, progress);
}

// Trajectory columns: t, then x, y, theta_b of the plugin model, of the
// analytic model and (NaN without one) of the reference.
std::vector<double> TrajectoryValues(const compare::CompareResult& r) {
  std::vector<double> values;
  values.reserve(r.rows.size() * 10);
  for (const compare::TrajectoryRow& row : r.rows) {
    values.push_back(row.t);
    for (int i = 0; i < 3; ++i) values.push_back(row.plugin[i]);
    for (int i = 0; i < 3; ++i) values.push_back(row.analytic[i]);
    for (int i = 0; i < 3; ++i) {
      values.push_back(row.reference ? (*row.reference)[i] : NAN);
    }
  }
  return values;
}

nb::tuple Compare(const std::string& fish, const Pairs& gait, double duration,
                  double average_from, double initial_speed,
                  std::optional<double> timestep, const std::string& reference,
                  bool diagnose) {
  std::string json;
  std::vector<double> trajectories;
  {
    nb::gil_scoped_release unlocked;
    assets::InterruptScope interrupt_scope;
    compare::FishSource source = compare::LoadFish(fish);
    compare::CompareSettings settings;
    settings.gait = gait;
    settings.duration = duration;
    settings.average_from = average_from;
    settings.initial_speed = initial_speed;
    settings.timestep = timestep;
    settings.reference = reference;
    settings.diagnose = diagnose;
    settings.interruptible = true;
    const compare::CompareResult r = compare::Compare(source, settings);
    nlohmann::json j = compare::ModelsJson(r);
    j["gait"] = r.gait;
    j["morphology"] = source.morphology.ToConfigString();
    json = j.dump();
    trajectories = TrajectoryValues(r);
  }
  return nb::make_tuple(json, TableArray(std::move(trajectories), 10));
}

}  // namespace

void BindRuns(nb::module_& m) {
  m.def("run", &Run, nb::arg("model"), nb::arg("xml"), nb::arg("base_dir"),
        nb::arg("gait"), nb::arg("keys"), nb::arg("progress"),
        "Runs a model with its gait and the keys of request_keys('run'): "
        "(summary JSON, gait, columns, series).");
  m.def("compare", &Compare, nb::arg("fish"), nb::arg("gait"),
        nb::arg("duration"), nb::arg("average_from"), nb::arg("initial_speed"),
        nb::arg("timestep").none(), nb::arg("reference"), nb::arg("diagnose"),
        "The plugin model against the analytic model: (JSON, trajectories).");
}

}  // namespace finwing::python
