// finwing.sweep and finwing.tunnel: the resumable parallel grid runs of
// `finwing sweep` and `finwing tunnel`, into an output folder that the
// Python layer reads back (grid.csv, tunnel.csv). The GIL is released while
// they run; their worker threads never call Python.
#include <nanobind/nanobind.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/string.h>

#include <map>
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

// `keys` are sweep::SweepKeys()'s; `out_is_temporary`: the caller removes
// the folder afterwards.
std::string Sweep(const std::map<std::string, std::string>& keys,
                  bool out_is_temporary, bool progress) {
  nb::gil_scoped_release unlocked;
  sweep::SweepSettings settings;
  sweep::SweepKeys().Read(keys, &settings);
  settings.out_is_temporary = out_is_temporary;
  settings.progress = progress;
  const sweep::SweepSummary summary = sweep::RunExperimentSweep(settings);
  nlohmann::json j = ReportJson(summary.run);
  j["name"] = summary.name;
  return j.dump();
}

std::string Tunnel(const std::map<std::string, std::string>& keys,
                   bool out_is_temporary, bool progress) {
  nb::gil_scoped_release unlocked;
  tunnel::TunnelOptions o;
  tunnel::TunnelKeys().Read(keys, &o);
  o.out_is_temporary = out_is_temporary;
  o.progress = progress;
  const tunnel::TunnelReport report = tunnel::RunTunnel(o);
  nlohmann::json j = ReportJson(report.run);
  j["ok"] = report.ok;
  return j.dump();
}

}  // namespace

void BindSweeps(nb::module_& m) {
  m.def("sweep", &Sweep, nb::arg("keys"), nb::arg("out_is_temporary"),
        nb::arg("progress"),
        "Runs or resumes an experiment's sweep (keys: request_keys('sweep')) "
        "into its `out`; a JSON report.");
  m.def("tunnel", &Tunnel, nb::arg("keys"), nb::arg("out_is_temporary"),
        nb::arg("progress"),
        "Runs or resumes a wind-tunnel campaign (keys: request_keys('tunnel'))"
        " into its `out`; a JSON report.");
}

}  // namespace finwing::python
