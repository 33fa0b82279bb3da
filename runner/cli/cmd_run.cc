// finwing run MODEL [--gait key=value ...] [--duration S] [--out DIR]: the
// keys are run::ModelRunKeys()'s.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "runner/output/cli_keys.h"
#include "runner/run/model_run.h"

namespace finwing::cli {

void AddRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run a model with its gait");
  auto s = std::make_shared<run::ModelRunSettings>();
  auto keys = std::make_shared<output::KeyTexts>();
  output::AddKeyOptions(cmd, run::ModelRunKeys().decls(), keys);
  cmd->add_option(
         "--gait", s->gait,
         "Gait keys key=value (repeatable, several at once): "
         "omega_hz, amp_deg, phase_deg, wave_deg, mean_deg, shape, ...")
      ->expected(1, -1);
  cmd->add_flag("--quiet", s->quiet, "No progress bar");
  cmd->callback([s, keys] {
    run::ModelRunKeys().Read(*keys, s.get());
    run::RunModel(*s, std::cout);
  });
}

}  // namespace finwing::cli
