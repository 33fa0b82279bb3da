// Subcommands of the finwing program; each file adds one to the app.
#pragma once

#include <CLI/CLI.hpp>

namespace finwing::cli {

void AddValidateCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);
void AddModelCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);
void AddCompareCommand(CLI::App& app);
void AddPhaseSweepCommand(CLI::App& app);
void AddSweepCommand(CLI::App& app);
void AddMergeCommand(CLI::App& app);
void AddOptimizeCommand(CLI::App& app);
void AddPlotCommand(CLI::App& app);
void AddRenderCommand(CLI::App& app);
void AddAssetsCommand(CLI::App& app);
void AddWaveformCommand(CLI::App& app);
void AddAveragingCommand(CLI::App& app);
void AddCartFinCommand(CLI::App& app);
void AddTunnelCommand(CLI::App& app);
void AddTrimCommand(CLI::App& app);

}  // namespace finwing::cli
