// finwing.sweep and finwing.tunnel: the resumable parallel grid runs of
// `finwing sweep` and `finwing tunnel`, into an output folder that the
// Python layer reads back (grid.csv, tunnel.csv). The GIL is released while
// they run; their worker threads never call Python.
#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>

#include <nlohmann/json.hpp>
#include <string>

#include "python/bindings/bindings.h"
#include "runner/sweep/experiment_sweep.h"
#include "runner/tunnel/tunnel_sweep.h"

namespace nb = nanobind;

namespace finwing::python {
namespace {

nlohmann::json ReportJson(const sweep::GridRunReport& run) {
  return {{"points", run.points},
          {"resumed", run.resumed},
          {"evaluated", run.evaluated},
          {"wall_seconds", run.wall_seconds},
          {"busy_seconds", run.busy_seconds},
          {"workers", run.workers},
          {"status_counts", run.status_counts}};
}

std::string Sweep(const std::string& experiment, const std::string& out,
                  bool out_is_temporary, int threads, bool fixed_horizon,
                  bool progress) {
  nb::gil_scoped_release unlocked;
  sweep::SweepSettings settings;
  settings.experiment = experiment;
  settings.out = out;
  settings.out_is_temporary = out_is_temporary;
  settings.threads = threads;
  settings.fixed_horizon = fixed_horizon;
  settings.progress = progress;
  const sweep::SweepSummary summary = sweep::RunExperimentSweep(settings);
  nlohmann::json j = ReportJson(summary.run);
  j["name"] = summary.name;
  return j.dump();
}

std::string Tunnel(const std::string& model, const std::string& alpha_deg,
                   const std::string& re, const std::string& freq_hz,
                   const std::string& out, int threads, int settle_periods,
                   int periods, int min_steps, bool progress) {
  nb::gil_scoped_release unlocked;
  tunnel::TunnelOptions o;
  o.model = model;
  o.alpha_deg = alpha_deg;
  o.re = re;
  o.freq_hz = freq_hz;
  o.out = out;
  o.threads = threads;
  o.settings.settle_periods = settle_periods;
  o.settings.periods = periods;
  o.settings.min_steps = min_steps;
  o.progress = progress;
  const tunnel::TunnelReport report = tunnel::RunTunnel(o);
  nlohmann::json j = ReportJson(report.run);
  j["ok"] = report.ok;
  return j.dump();
}

}  // namespace

void BindSweeps(nb::module_& m) {
  m.def("sweep", &Sweep, nb::arg("experiment"), nb::arg("out"),
        nb::arg("out_is_temporary"), nb::arg("threads"),
        nb::arg("fixed_horizon"), nb::arg("progress"),
        "Runs or resumes an experiment's sweep into `out`; a JSON report.");
  m.def("tunnel", &Tunnel, nb::arg("model"), nb::arg("alpha_deg"),
        nb::arg("re"), nb::arg("freq_hz"), nb::arg("out"), nb::arg("threads"),
        nb::arg("settle_periods"), nb::arg("periods"), nb::arg("min_steps"),
        nb::arg("progress"),
        "Runs or resumes a wind-tunnel campaign into `out`; a JSON report.");
}

}  // namespace finwing::python
