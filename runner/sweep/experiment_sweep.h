// `finwing sweep`: the gait grid of an experiment (Sec. 4.1.2) on the fish
// models (fish_sweep.h) and the resumable parallel grid runner
// (grid_runner.h), over threads or MPI ranks, whole or as one shard.
// Outputs in the --out folder: journal.tsv and grid.csv (the runner's) and
// sweep.json: provenance, the experiment (file, text, SHA-256, canonical
// plan), axes, mode, model hashes, fingerprint, shard, timings and status
// counts; it is what finwing optimize and finwing merge read back.
#pragma once

#include <string>

#include "plugins/config/request_keys.h"
#include "runner/sweep/grid.h"
#include "runner/sweep/grid_runner.h"

namespace finwing::sweep {

// The keys are declared once, in SweepKeys().
struct SweepSettings {
  std::string experiment;  // the experiment file (experiment.h)
  std::string out;         // the output folder
  // `out` is a temporary folder the caller removes afterwards.
  bool out_is_temporary = false;
  int threads = 0;  // worker threads (0: all cores)
  Shard shard;      // the part of the grid to run
  // The dissertation's fixed horizon instead of the experiment's [run] mode.
  bool fixed_horizon = false;
  bool progress = true;  // the progress bar (on MPI rank 0)
};

struct SweepSummary {
  std::string name;   // the experiment's
  GridRunReport run;  // run.root is false on MPI ranks other than 0
  bool mpi = false;   // the workers were MPI ranks, not threads
};

// The keys of `finwing sweep` and finwing.sweep.
const RequestKeys<SweepSettings>& SweepKeys();

// Runs (or resumes) the sweep under MPI when launched by mpirun; rank 0
// writes sweep.json. Throws ConfigError for a bad experiment or a journal
// of another one.
SweepSummary RunExperimentSweep(const SweepSettings& settings);

}  // namespace finwing::sweep
