// finwing sweep EXPERIMENT.toml --out DIR [--threads N] [--shard K/N]
//   [--fixed-horizon]: the gait grid of an experiment (Sec. 4.1.2), resumable,
// in parallel over threads or MPI ranks (mpirun -n N finwing sweep ...), see
// runner/sweep/experiment_sweep.h.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "runner/output/cli_keys.h"
#include "runner/sweep/experiment_sweep.h"

namespace finwing::cli {
namespace {

struct SweepOptions {
  sweep::SweepSettings settings;
  std::shared_ptr<output::KeyTexts> keys = std::make_shared<output::KeyTexts>();
  bool quiet = false;
};

void PrintSummary(const sweep::SweepSummary& s, const std::string& out) {
  const auto& r = s.run;
  std::cout << s.name << ": " << r.points << " points (" << r.resumed
            << " from the journal, " << r.evaluated << " run) in "
            << r.wall_seconds << " s with " << r.workers
            << (s.mpi ? " worker ranks" : " threads");
  for (const auto& [k, v] : r.status_counts) std::cout << ", " << v << " " << k;
  std::cout << "\n  wrote " << out << "/grid.csv, " << out << "/sweep.json\n";
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep", "Run the gait grid of an experiment (resumable, parallel)");
  auto o = std::make_shared<SweepOptions>();
  output::AddKeyOptions(cmd, sweep::SweepKeys().decls(), o->keys);
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  cmd->callback([o] {
    sweep::SweepKeys().Read(*o->keys, &o->settings);
    o->settings.progress = !o->quiet;
    const auto summary = sweep::RunExperimentSweep(o->settings);
    if (summary.run.root) PrintSummary(summary, o->settings.out);
  });
}

}  // namespace finwing::cli
