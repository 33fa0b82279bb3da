// finwing accuracy --out DIR [--only PATTERN ...] [--timestep S]
//   [--threads N] [--strict] [--update-docs FILE.md] [--list]: the plugin
// model against the analytic model over 404 gaits, resumable
// (runner/compare/accuracy_outputs.h, docs/analytic.md).
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>

#include "plugins/config/config.h"
#include "runner/compare/accuracy_outputs.h"
#include "runner/output/validators.h"
#include "runner/sweep/grid_runner.h"

namespace finwing::cli {

void AddAccuracyCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "accuracy",
      "Compare the plugin model with the analytic model over a grid of gaits");
  struct Options {
    compare::AccuracyCommand command;
    double timestep = std::nan("");  // NaN: the time-step policy
    int threads = 0;
    bool quiet = false;
    bool list = false;
  };
  auto o = std::make_shared<Options>();
  compare::AccuracyCommand& c = o->command;
  cmd->add_option("--out", c.grid.out,
                  "Output folder: accuracy.csv, accuracy.json, accuracy.md "
                  "and the journal a rerun resumes from (required)");
  cmd->add_option("--only", c.only,
                  "Run only the cases whose names match one of these "
                  "regular expressions (see --list)")
      ->expected(1, -1);
  cmd->add_option(
         "--timestep", o->timestep,
         "Plugin model time step [s] (the time-step policy, docs/timestep.md)")
      ->check(output::NumberCheck(
          [](double v) { return v > 0 && std::isfinite(v); },
          [](double v) {
            return "--timestep: expected a value in (0, inf) s, got " +
                   std::to_string(v);
          }));
  cmd->add_option("--threads", o->threads, "Worker threads (0: all cores)")
      ->check(output::ThreadsCheck());
  cmd->add_flag("--strict", c.strict,
                "Exit with an error when any case fails the rule");
  cmd->add_option("--update-docs", c.update_docs,
                  "Replace the section between <!-- accuracy-table:begin --> "
                  "and <!-- accuracy-table:end --> of this markdown file with "
                  "the summary");
  cmd->add_flag("--list", o->list, "Print the names of the cases and exit");
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  cmd->callback([o] {
    compare::AccuracyCommand& command = o->command;
    if (o->list) {
      for (const auto& k : compare::SelectCases(command.only)) {
        std::cout << k.name << "\n";
      }
      return;
    }
    if (command.grid.out.empty()) {
      throw ConfigError(
          "--out: required (the folder of the results and of the journal)");
    }
    if (!std::isnan(o->timestep)) command.grid.models.timestep = o->timestep;
    command.grid.threads = sweep::WorkerThreads(o->threads);
    command.grid.progress = !o->quiet;
    compare::RunAccuracy(command, std::cout);
  });
}

}  // namespace finwing::cli
