// finwing bench: step time with the plugins over the step time of the same
// tree in stock MuJoCo, both replaying the plugin model's recorded motion
// (runner/run/bench.h).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "runner/run/bench.h"

namespace finwing::cli {

void AddBenchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "bench",
      "Step time with finwing's plugins over stock MuJoCo's on the same tree");
  auto s = std::make_shared<run::BenchSettings>();
  cmd->add_option("--case", s->cases, "Cases to run (default all)")
      ->check(CLI::IsMember(run::BenchCaseNames()));
  cmd->add_option("--steps", s->steps, "Steps per timed block")
      ->check(CLI::Range(1, 1000000000));
  cmd->add_option("--repeats", s->repeats, "Timed blocks per case (median)")
      ->check(CLI::Range(1, 1000000));
  cmd->callback([s] { run::RunBench(*s, std::cout); });
}

}  // namespace finwing::cli
