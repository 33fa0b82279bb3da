#include "runner/sweep/experiment_sweep.h"

#include <memory>
#include <nlohmann/json.hpp>

#include "assets/output_file.h"
#include "runner/output/provenance.h"
#include "runner/output/validators.h"
#include "runner/sweep/fish_sweep.h"
#include "runner/sweep/mpi_context.h"

namespace finwing::sweep {
namespace {

nlohmann::json TimingsJson(const GridRunReport& r, int mpi_ranks) {
  const double busy = r.busy_seconds;
  return {{"wall_seconds", r.wall_seconds},
          {"busy_seconds", busy},
          {"workers", r.workers},
          {"mpi_ranks", mpi_ranks},
          {"resumed", r.resumed},
          {"evaluated", r.evaluated},
          {"gaits_per_second",
           r.wall_seconds > 0 ? r.evaluated / r.wall_seconds : 0.0},
          {"gaits_per_second_per_worker", busy > 0 ? r.evaluated / busy : 0.0},
          {"parallel_efficiency", r.wall_seconds > 0 && r.workers > 0
                                      ? busy / (r.wall_seconds * r.workers)
                                      : 0.0}};
}

nlohmann::json SweepJson(const Experiment& e, const FishModels& models,
                         const std::string& fingerprint, const Shard& shard,
                         const GridRunReport& report) {
  nlohmann::json j;
  j["provenance"] = output::Provenance();
  j["experiment"] = {{"file", e.path},
                     {"name", e.name},
                     {"description", e.description},
                     {"sha256", output::Sha256Hex(e.text)},
                     {"text", e.text},
                     {"plan", CanonicalPlan(e)}};
  nlohmann::json axes = nlohmann::json::array();
  for (const auto& a : e.axes) {
    axes.push_back(
        {{"key", a.name}, {"spec", a.spec}, {"count", a.values.size()}});
  }
  j["axes"] = axes;
  j["mode"] = e.run.fixed_horizon ? "fixed" : "steady";
  j["models"] = models.hashes();
  j["fingerprint"] = fingerprint;
  j["shard"] = shard.ToString();
  j["points_total"] = models.grid().size();
  j["points"] = report.points;
  j["columns"] = GridCsvHeader(models.grid(), models.columns());
  j["timings"] = TimingsJson(report, Mpi().size());
  nlohmann::json status = nlohmann::json::object();
  for (const auto& [k, v] : report.status_counts) status[k] = v;
  j["status"] = status;
  return j;
}

}  // namespace

const RequestKeys<SweepSettings>& SweepKeys() {
  using S = SweepSettings;
  static const RequestKeys<S> keys = [] {
    RequestKeys<S> k("sweep");
    k.Text(
         "experiment", [](S& s) -> std::string& { return s.experiment; },
         "Experiment file (TOML, docs/sweeps.md)", true, true)
        .Text(
            "out", [](S& s) -> std::string& { return s.out; },
            "Output folder (grid.csv, sweep.json, journal.tsv)", true)
        .Whole(
            "threads", [](S& s) -> int& { return s.threads; }, 0, 4096,
            "Worker threads (0: all cores)")
        .Parsed<Shard>(
            "shard", [](S& s) -> Shard& { return s.shard; }, ParseShard,
            [](const Shard& shard) -> std::optional<std::string> {
              if (shard.whole()) return std::nullopt;
              return shard.ToString();
            },
            "K/N with 1 <= K <= N",
            "Run shard K of N (job arrays; join with finwing merge)")
        .Flag(
            "fixed_horizon", [](S& s) -> bool& { return s.fixed_horizon; },
            "The dissertation's fixed horizon: 30 s, averages over t >= "
            "10 s (the experiment's [run] duration and average_from)");
    return k;
  }();
  return keys;
}

SweepSummary RunExperimentSweep(const SweepSettings& s) {
  SweepKeys().Check(s);
  MpiSession mpi_session;
  Experiment e = LoadExperiment(s.experiment);
  if (s.fixed_horizon) e.run.fixed_horizon = true;
  const FishModels models(e);
  const std::string fingerprint =
      output::Sha256Hex(models.Fingerprint() + "\nshard=" + s.shard.ToString());
  GridRunOptions run;
  run.out_dir = s.out;
  run.out_is_temporary = s.out_is_temporary;
  run.fingerprint = fingerprint;
  run.result_columns = models.columns();
  run.threads = WorkerThreads(s.threads);
  run.shard = s.shard;
  run.progress = s.progress && Mpi().root();
  run.label = e.name;
  SweepSummary summary{e.name, {}, Mpi().active()};
  summary.run = RunGrid(
      models.grid(),
      [&models] { return std::make_unique<FishEvaluator>(models); }, run);
  if (summary.run.root) {
    assets::WriteFileAtomically(
        s.out + "/sweep.json",
        SweepJson(e, models, fingerprint, s.shard, summary.run).dump(2) + "\n");
  }
  return summary;
}

}  // namespace finwing::sweep
