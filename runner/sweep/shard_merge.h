// `finwing merge`: joins the shards of one sweep (finwing sweep --shard K/N,
// e.g. from a Slurm job array) into the grid.csv one process would have
// written, and a sweep.json of shard 1/1 that keeps each shard's timings.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace finwing::sweep {

struct MergeSummary {
  size_t shards = 0;
  size_t points = 0;
};

// The shards must be of one experiment (plan, models and columns agree),
// of one split, each given once, all present and finished. Throws
// ConfigError naming the shard folder before anything is written.
MergeSummary MergeShards(const std::vector<std::string>& shard_dirs,
                         const std::string& out);

}  // namespace finwing::sweep
