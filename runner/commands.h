// Subcommands of the finwing program; each file adds one to the app.
#pragma once

#include <CLI/CLI.hpp>

namespace finwing::cli {

void AddValidateCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);
void AddModelCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);
void AddPhaseSweepCommand(CLI::App& app);

}  // namespace finwing::cli
