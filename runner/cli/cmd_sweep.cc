// finwing sweep EXPERIMENT.toml --out DIR [--threads N] [--shard K/N]
//   [--fixed-horizon]: the gait grid of an experiment (Sec. 4.1.2), resumable,
// in parallel over threads or MPI ranks (mpirun -n N finwing sweep ...).
#include <algorithm>
#include <iostream>
#include <memory>
#include <thread>

#include "assets/output_file.h"
#include "runner/cli/commands.h"
#include "runner/output/provenance.h"
#include "runner/sweep/fish_sweep.h"
#include "runner/sweep/grid_runner.h"
#include "runner/sweep/mpi_context.h"

namespace finwing::cli {
namespace {

struct SweepOptions {
  std::string experiment;
  std::string out;
  int threads = 0;
  std::string shard;
  bool fixed_horizon = false;
  bool quiet = false;
};

nlohmann::json StatusJson(const std::map<std::string, size_t>& counts) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : counts) j[k] = v;
  return j;
}

void SweepCommand(const SweepOptions& o) {
  sweep::MpiSession mpi_session;
  const auto& mpi = sweep::Mpi();
  sweep::Experiment e = sweep::LoadExperiment(o.experiment);
  if (o.fixed_horizon) e.run.fixed_horizon = true;
  sweep::Shard shard;
  if (!o.shard.empty()) shard = sweep::ParseShard(o.shard, "--shard");
  if (o.threads < 0) {
    throw ConfigError(
        "--threads: expected a whole number >= 1 (0: all "
        "cores), got " +
        std::to_string(o.threads));
  }
  const sweep::FishModels models(e);
  const std::string fingerprint =
      output::Sha256Hex(models.Fingerprint() + "\nshard=" + shard.ToString());
  sweep::GridRunOptions run;
  run.out_dir = o.out;
  run.fingerprint = fingerprint;
  run.result_columns = models.columns();
  run.threads = o.threads > 0
                    ? o.threads
                    : std::max(1u, std::thread::hardware_concurrency());
  run.shard = shard;
  run.progress = !o.quiet && mpi.root();
  run.label = e.name;
  const auto report = sweep::RunGrid(
      models.grid(),
      [&models] { return std::make_unique<sweep::FishEvaluator>(models); },
      run);
  if (!report.root) return;
  nlohmann::json j;
  j["provenance"] = output::Provenance();
  j["experiment"] = {{"file", e.path},
                     {"name", e.name},
                     {"description", e.description},
                     {"sha256", output::Sha256Hex(e.text)},
                     {"text", e.text},
                     {"plan", sweep::CanonicalPlan(e)}};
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
  j["columns"] = sweep::GridCsvHeader(models.grid(), models.columns());
  const double busy = report.busy_seconds;
  j["timings"] = {
      {"wall_seconds", report.wall_seconds},
      {"busy_seconds", busy},
      {"workers", report.workers},
      {"mpi_ranks", mpi.size()},
      {"resumed", report.resumed},
      {"evaluated", report.evaluated},
      {"gaits_per_second",
       report.wall_seconds > 0 ? report.evaluated / report.wall_seconds : 0.0},
      {"gaits_per_second_per_worker", busy > 0 ? report.evaluated / busy : 0.0},
      {"parallel_efficiency",
       report.wall_seconds > 0 && report.workers > 0
           ? busy / (report.wall_seconds * report.workers)
           : 0.0}};
  j["status"] = StatusJson(report.status_counts);
  assets::WriteFileAtomically(o.out + "/sweep.json", j.dump(2) + "\n");
  std::cout << e.name << ": " << report.points << " points (" << report.resumed
            << " from the journal, " << report.evaluated << " run) in "
            << report.wall_seconds << " s with " << report.workers
            << (mpi.active() ? " worker ranks" : " threads");
  for (const auto& [k, v] : report.status_counts)
    std::cout << ", " << v << " " << k;
  std::cout << "\n  wrote " << o.out << "/grid.csv, " << o.out
            << "/sweep.json\n";
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep", "Run the gait grid of an experiment (resumable, parallel)");
  auto o = std::make_shared<SweepOptions>();
  cmd->add_option("experiment", o->experiment, "Experiment file (TOML)")
      ->required();
  cmd->add_option("--out", o->out,
                  "Output folder (grid.csv, sweep.json, "
                  "journal.tsv)")
      ->required();
  cmd->add_option("--threads", o->threads, "Worker threads (0: all cores)");
  cmd->add_option("--shard", o->shard,
                  "Run shard K of N (job arrays; join with finwing merge)");
  cmd->add_flag("--fixed-horizon", o->fixed_horizon,
                "The dissertation's fixed horizon: 30 s, averages over "
                "t >= 10 s (the experiment's [run] duration/average_from)");
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  cmd->callback([o] { SweepCommand(*o); });
}

}  // namespace finwing::cli
