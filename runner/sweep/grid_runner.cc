#include "runner/sweep/grid_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "assets/interrupt.h"
#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "plugins/config/number_text.h"
#include "plugins/host/simulation.h"
#include "runner/output/progress.h"
#include "runner/sweep/journal.h"
#include "runner/sweep/mpi_context.h"

namespace finwing::sweep {
namespace {

using Clock = std::chrono::steady_clock;

// MPI tags: a worker's result (or its first request), the master's next
// point, the master's stop, a worker's fatal error.
constexpr int kTagResult = 1;
constexpr int kTagWork = 2;
constexpr int kTagStop = 3;
constexpr int kTagError = 4;

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

PointResult EvaluateSafely(PointEvaluator& evaluator, size_t index,
                           const std::vector<double>& point, size_t columns) {
  PointResult r;
  try {
    r = evaluator.Evaluate(index, point);
  } catch (const SimulationError& e) {
    r = PointResult{"diverged", {}, e.what()};
  }
  r.values.resize(columns, std::nan(""));
  for (char& c : r.status) {
    if (c == '\t' || c == '\n' || c == ',' || c == ' ') c = '_';
  }
  if (r.status.empty()) r.status = "unknown";
  return r;
}

std::vector<size_t> Todo(const Grid& grid, const Shard& shard,
                         const std::map<size_t, GridRow>& done,
                         size_t& shard_points) {
  std::vector<size_t> todo;
  shard_points = 0;
  for (size_t i = 0; i < grid.size(); ++i) {
    if (!shard.Owns(i)) continue;
    ++shard_points;
    if (!done.count(i)) todo.push_back(i);
  }
  return todo;
}

// Counts statuses and writes grid.csv once the shard is complete.
void Finish(const Grid& grid, const GridRunOptions& o, const Journal& journal,
            GridRunReport& report) {
  std::vector<GridRow> rows;
  for (const auto& [i, row] : journal.rows()) {
    if (!o.shard.Owns(i) || i >= grid.size()) continue;
    rows.push_back(row);
    ++report.status_counts[row.result.status];
  }
  if (rows.size() != report.points) {
    throw std::runtime_error(o.out_dir + ": " + std::to_string(rows.size()) +
                             " of " + std::to_string(report.points) +
                             " points finished; run the same command again");
  }
  WriteGridCsv(o.out_dir + "/grid.csv", grid, o.result_columns, rows);
}

void RunThreads(const Grid& grid, const EvaluatorFactory& factory,
                const GridRunOptions& o, Journal& journal,
                const std::vector<size_t>& todo, GridRunReport& report,
                output::ProgressBar& progress) {
  const int threads =
      std::max(1, std::min<int>(o.threads, std::max<size_t>(todo.size(), 1)));
  report.workers = threads;
  std::vector<std::unique_ptr<PointEvaluator>> evaluators;
  for (int t = 0; t < threads; ++t) evaluators.push_back(factory());
  std::atomic<size_t> next{0};
  std::mutex mutex;
  std::exception_ptr failure;
  std::atomic<bool> stop{false};
  auto last_sync = Clock::now();
  auto work = [&](PointEvaluator& evaluator) {
    while (!stop.load() && !assets::InterruptRequested()) {
      const size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      const size_t index = todo[k];
      try {
        const auto t0 = Clock::now();
        GridRow row{index, EvaluateSafely(evaluator, index, grid.Point(index),
                                          o.result_columns.size())};
        const double busy =
            std::chrono::duration<double>(Clock::now() - t0).count();
        const std::string line = EncodeJournalLine(row);
        std::lock_guard<std::mutex> lock(mutex);
        journal.Append(row, line);
        report.busy_seconds += busy;
        ++report.evaluated;
        if (Clock::now() - last_sync > std::chrono::seconds(2)) {
          journal.Sync();
          last_sync = Clock::now();
        }
        if (o.on_point) o.on_point(index, row.result);
        progress.Update(static_cast<double>(report.resumed + report.evaluated));
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        stop.store(true);
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) {
    pool.emplace_back(work, std::ref(*evaluators[t]));
  }
  work(*evaluators[0]);
  for (auto& th : pool) th.join();
  journal.Sync();
  if (failure) std::rethrow_exception(failure);
}

// Rank 0 of an MPI run: hands out points, journals the results.
void RunMpiMaster(const GridRunOptions& o, Journal& journal,
                  const std::vector<size_t>& todo, GridRunReport& report,
                  output::ProgressBar& progress) {
  const MpiContext& mpi = Mpi();
  report.workers = mpi.size() - 1;
  size_t next = 0;
  int running = mpi.size() - 1;
  std::string error;
  auto last_sync = Clock::now();
  while (running > 0) {
    int tag = 0;
    std::string text;
    const int from = mpi.Receive(tag, text);
    if (tag == kTagError) {
      if (error.empty()) error = "rank " + std::to_string(from) + ": " + text;
    } else if (!text.empty()) {
      // "<busy seconds>\n<journal line>"
      const size_t nl = text.find('\n');
      const std::string line = text.substr(nl + 1);
      const auto row = nl == std::string::npos || line.empty()
                           ? std::nullopt
                           : DecodeJournalLine(line.substr(0, line.size() - 1),
                                               o.result_columns.size());
      if (!row) {
        error = "rank " + std::to_string(from) + " sent a damaged result";
      } else {
        journal.Append(*row, line);
        ++report.evaluated;
        report.busy_seconds += std::atof(text.substr(0, nl).c_str());
        if (o.on_point) o.on_point(row->index, row->result);
        progress.Update(static_cast<double>(report.resumed + report.evaluated));
        if (Clock::now() - last_sync > std::chrono::seconds(2)) {
          journal.Sync();
          last_sync = Clock::now();
        }
      }
    }
    if (error.empty() && !assets::InterruptRequested() && next < todo.size()) {
      mpi.Send(from, kTagWork, std::to_string(todo[next++]));
    } else {
      mpi.Send(from, kTagStop, "");
      --running;
    }
  }
  journal.Sync();
  if (!error.empty()) throw std::runtime_error(error);
}

void RunMpiWorker(const Grid& grid, const EvaluatorFactory& factory,
                  const GridRunOptions& o, GridRunReport& report) {
  const MpiContext& mpi = Mpi();
  std::unique_ptr<PointEvaluator> evaluator;
  std::string message;
  int tag = kTagResult;
  try {
    evaluator = factory();
  } catch (const std::exception& e) {
    tag = kTagError;
    message = e.what();
  }
  while (true) {
    mpi.Send(0, tag, message);
    int got = 0;
    std::string text;
    mpi.ReceiveFrom(0, got, text);
    if (got != kTagWork) break;
    const size_t index = std::stoull(text);
    try {
      const auto t0 = Clock::now();
      GridRow row{index, EvaluateSafely(*evaluator, index, grid.Point(index),
                                        o.result_columns.size())};
      const double busy =
          std::chrono::duration<double>(Clock::now() - t0).count();
      report.busy_seconds += busy;
      ++report.evaluated;
      message = FormatNumber(busy) + "\n" + EncodeJournalLine(row);
      tag = kTagResult;
    } catch (const std::exception& e) {
      message = std::string("point ") + std::to_string(index) + ": " + e.what();
      tag = kTagError;
    }
  }
}

}  // namespace

std::vector<std::string> GridCsvHeader(
    const Grid& grid, const std::vector<std::string>& columns) {
  std::vector<std::string> h{"index"};
  for (const auto& a : grid.axes()) h.push_back(a.name);
  h.insert(h.end(), columns.begin(), columns.end());
  h.push_back("status");
  h.push_back("reason");
  return h;
}

void WriteGridCsv(const std::string& path, const Grid& grid,
                  const std::vector<std::string>& columns,
                  std::vector<GridRow> rows) {
  std::sort(rows.begin(), rows.end(), [](const GridRow& a, const GridRow& b) {
    return a.index < b.index;
  });
  std::string text;
  const auto header = GridCsvHeader(grid, columns);
  for (size_t i = 0; i < header.size(); ++i) {
    text += (i ? "," : "") + header[i];
  }
  text += "\n";
  for (const auto& row : rows) {
    text += std::to_string(row.index);
    for (double v : grid.Point(row.index)) text += "," + FormatNumber(v);
    for (double v : row.result.values) text += "," + FormatNumber(v);
    text += "," + row.result.status + "," + CsvField(row.result.reason) + "\n";
  }
  assets::WriteFileAtomically(path, text);
}

void RequireOutFolder(const std::string& out_dir) {
  if (out_dir.empty()) {
    throw ConfigError(
        "key 'out': a folder is required (the journal and the results go "
        "there)");
  }
}

GridRunReport RunGrid(const Grid& grid, const EvaluatorFactory& factory,
                      const GridRunOptions& o) {
  const auto wall0 = Clock::now();
  const MpiContext& mpi = Mpi();
  RequireOutFolder(o.out_dir);
  GridRunReport report;
  report.root = mpi.root();
  if (mpi.active() && !mpi.root()) {
    RunMpiWorker(grid, factory, o, report);
    report.wall_seconds =
        std::chrono::duration<double>(Clock::now() - wall0).count();
    return report;
  }
  assets::EnsureOutputDir(o.out_dir);
  Journal journal(o.out_dir + "/journal.tsv", o.fingerprint, o.result_columns);
  const auto todo = Todo(grid, o.shard, journal.rows(), report.points);
  report.resumed = report.points - todo.size();
  // Ctrl-C: finish the points in flight, keep the journal, stop cleanly.
  assets::InterruptScope interrupt_scope;
  {
    output::ProgressBar progress(o.label, static_cast<double>(report.points),
                                 "points", o.progress);
    if (mpi.active()) {
      RunMpiMaster(o, journal, todo, report, progress);
    } else if (!todo.empty()) {
      RunThreads(grid, factory, o, journal, todo, report, progress);
    }
    progress.Update(static_cast<double>(report.resumed + report.evaluated));
  }
  if (const int signal = assets::InterruptSignal()) {
    const std::string done =
        "interrupted by " + assets::SignalName(signal) + ": " +
        std::to_string(report.resumed + report.evaluated) + " of " +
        std::to_string(report.points) + " points ";
    if (o.out_is_temporary) {
      throw assets::Interrupted(
          done +
              "were finished in a temporary folder, which is removed; give "
              "an output folder (key 'out') for a run that can be resumed",
          signal);
    }
    throw assets::Interrupted(done + "are in " + o.out_dir +
                                  "/journal.tsv; run the same command again "
                                  "to resume",
                              signal);
  }
  Finish(grid, o, journal, report);
  report.wall_seconds =
      std::chrono::duration<double>(Clock::now() - wall0).count();
  return report;
}

int WorkerThreads(int requested) {
  if (requested > 0) return requested;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace finwing::sweep
