// The resumable parallel grid runner: a generic engine that evaluates every
// point of a Grid with a user callback and collects one row per point. Fish
// gait sweeps (`finwing sweep`) are one user; wind-tunnel sweeps are another.
//
// Use:
//   class MyEvaluator : public sweep::PointEvaluator {
//     sweep::PointResult Evaluate(size_t index,
//                                 const std::vector<double>& point) override;
//   };
//   sweep::GridRunOptions o;
//   o.out_dir = "out";                 // journal and grid.csv go here
//   o.fingerprint = Sha256Hex(...);    // everything that changes results
//   o.result_columns = {"lift", "thrust"};
//   o.threads = 2;
//   auto report = sweep::RunGrid(grid, [] {
//     return std::make_unique<MyEvaluator>(); }, o);
//
// Contract:
// - The factory is called once per worker thread (and per MPI rank); each
//   evaluator is used by one thread only, so it may own a Simulation.
// - Evaluate must be deterministic: the same point gives the same bits in any
//   thread or process. The engine then guarantees that grid.csv is identical
//   byte for byte for any thread count, any number of MPI ranks, any shard
//   split (after `finwing merge`) and any number of interruptions.
// - A point that fails returns a status other than "ok" and a reason; the
//   sweep goes on. An exception from Evaluate that is a SimulationError is
//   recorded as status "diverged" with its message; any other exception stops
//   the sweep (it is a bug or a bad configuration, not a result).
//
// Files in out_dir:
// - journal.tsv: append-only; a header line with the fingerprint, then one
//   line per finished point "index<TAB>status<TAB>v1...<TAB>reason<TAB>crc32".
//   Values are written in the shortest form that reads back to the same
//   double. A line whose checksum does not match (a write cut by SIGKILL or a
//   crash) is dropped on resume and its point run again, so no point is lost
//   and none is counted twice.
// - grid.csv: written atomically (temporary file + rename) from the journal
//   once every point of the shard is done; rows in grid order:
//   index, the axis values, the result columns, status, reason.
// Starting again with the same options resumes: finished points are read
// from the journal and not evaluated again. A journal with another
// fingerprint is refused (nothing is overwritten).
//
// MPI: when the process runs under mpirun with more than one rank
// (sweep::Mpi().active()), rank 0 keeps the journal and hands out points one
// at a time to the other ranks as they finish (dynamic load balancing);
// each other rank evaluates with one thread. Only rank 0 writes files.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "runner/sweep/grid.h"

namespace finwing::sweep {

struct PointResult {
  // "ok", or a one-word failure such as "diverged" or "not_steady".
  std::string status = "ok";
  std::vector<double> values;  // one per result column (NaN where unknown)
  std::string reason;          // why, when status != "ok"
};

class PointEvaluator {
 public:
  virtual ~PointEvaluator() = default;
  virtual PointResult Evaluate(size_t index,
                               const std::vector<double>& point) = 0;
};

using EvaluatorFactory = std::function<std::unique_ptr<PointEvaluator>()>;

struct GridRunOptions {
  std::string out_dir;  // required (key 'out')
  // out_dir is removed after the run (a caller's temporary folder): an
  // interrupted run cannot be resumed from it.
  bool out_is_temporary = false;
  // Identifies the experiment and everything that changes results; a
  // journal written under another fingerprint is refused.
  std::string fingerprint;
  std::vector<std::string> result_columns;
  int threads = 1;
  Shard shard;
  bool progress = true;
  std::string label = "sweep";
  // Called (from the thread that writes the journal) after each point.
  std::function<void(size_t index, const PointResult&)> on_point;
};

struct GridRunReport {
  size_t points = 0;     // points of the shard
  size_t resumed = 0;    // read back from the journal
  size_t evaluated = 0;  // evaluated by this run
  double wall_seconds = 0;
  double busy_seconds = 0;  // sum of the evaluation times of this run
  int workers = 0;          // threads, or MPI worker ranks
  std::map<std::string, size_t> status_counts;
  bool root = true;  // false on MPI ranks other than 0
};

// Throws ConfigError "key 'out': a folder is required ..." for an empty one
// (it would name the current folder).
void RequireOutFolder(const std::string& out_dir);

// Runs the grid as described above. Throws ConfigError for a journal of
// another experiment and std::runtime_error for I/O failures.
GridRunReport RunGrid(const Grid& grid, const EvaluatorFactory& factory,
                      const GridRunOptions& options);

// One finished point as stored in the journal and in grid.csv.
struct GridRow {
  size_t index = 0;
  PointResult result;
};

// The header of grid.csv for `grid` and `result_columns`.
std::vector<std::string> GridCsvHeader(const Grid& grid,
                                       const std::vector<std::string>& columns);
// Writes grid.csv atomically: rows sorted by index.
void WriteGridCsv(const std::string& path, const Grid& grid,
                  const std::vector<std::string>& columns,
                  std::vector<GridRow> rows);

// The worker threads for --threads N: N, or one per core for N = 0.
int WorkerThreads(int requested);

}  // namespace finwing::sweep
