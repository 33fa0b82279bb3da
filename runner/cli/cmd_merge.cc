// finwing merge --out DIR SHARD_DIR...: joins the shards of one sweep
// (finwing sweep --shard K/N, e.g. from a Slurm job array) into the grid.csv
// one process would have written, see runner/sweep/shard_merge.h.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "runner/sweep/shard_merge.h"

namespace finwing::cli {
namespace {

struct MergeOptions {
  std::string out;
  std::vector<std::string> shards;
};

}  // namespace

void AddMergeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "merge", "Join the shards of a sweep (finwing sweep --shard K/N)");
  auto o = std::make_shared<MergeOptions>();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("shards", o->shards, "The shard folders")->required();
  cmd->callback([o] {
    const auto merged = sweep::MergeShards(o->shards, o->out);
    std::cout << "merged " << merged.shards << " shards, " << merged.points
              << " points\n  wrote " << o->out << "/grid.csv, " << o->out
              << "/sweep.json\n";
  });
}

}  // namespace finwing::cli
