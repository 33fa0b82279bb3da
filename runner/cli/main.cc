// finwing: swim and fly by moving fins and wings, on MuJoCo.
#include <mujoco/mujoco.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "assets/interrupt.h"
#include "plugins/config/config.h"
#include "plugins/host/registry.h"
#include "plugins/host/simulation.h"
#include "runner/output/provenance.h"
#include "runner/output/version.h"

// The subcommands, one file each (runner/cli/cmd_*.cc).
namespace finwing::cli {
void AddValidateCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);
void AddModelCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);
void AddCompareCommand(CLI::App& app);
void AddAccuracyCommand(CLI::App& app);
void AddPhaseSweepCommand(CLI::App& app);
void AddSweepCommand(CLI::App& app);
void AddMergeCommand(CLI::App& app);
void AddOptimizeCommand(CLI::App& app);
void AddPlotCommand(CLI::App& app);
void AddRenderCommand(CLI::App& app);
void AddAssetsCommand(CLI::App& app);
void AddAttachCommand(CLI::App& app);
void AddWaveformCommand(CLI::App& app);
void AddAveragingCommand(CLI::App& app);
void AddCartFinCommand(CLI::App& app);
void AddTunnelCommand(CLI::App& app);
void AddTrimCommand(CLI::App& app);
void AddKeysCommand(CLI::App& app);
}  // namespace finwing::cli

int main(int argc, char** argv) try {
  CLI::App app{"finwing: quasi-steady fins and wings on MuJoCo " +
               std::string(finwing::kVersion) + " (MuJoCo " +
               mj_versionString() + ")"};
  app.set_version_flag("--version", std::string(finwing::kVersion) + " (" +
                                        finwing::kGitRevision + ")");
  // The library other MuJoCo programs load to get finwing's plugins.
  app.add_flag_callback(
      "--plugin-library",
      [] {
        std::cout << finwing::PluginLibraryPath() << "\n";
        throw CLI::Success();
      },
      "Print the absolute path of finwing's MuJoCo plugin library and exit");
  app.require_subcommand(1);
  finwing::output::SetCommandLine(argc, argv);
  finwing::cli::AddModelCommand(app);
  finwing::cli::AddRunCommand(app);
  finwing::cli::AddCompareCommand(app);
  finwing::cli::AddAccuracyCommand(app);
  finwing::cli::AddPhaseSweepCommand(app);
  finwing::cli::AddValidateCommand(app);
  finwing::cli::AddBenchCommand(app);
  finwing::cli::AddSweepCommand(app);
  finwing::cli::AddMergeCommand(app);
  finwing::cli::AddOptimizeCommand(app);
  finwing::cli::AddPlotCommand(app);
  finwing::cli::AddRenderCommand(app);
  finwing::cli::AddAssetsCommand(app);
  finwing::cli::AddAttachCommand(app);
  finwing::cli::AddWaveformCommand(app);
  finwing::cli::AddAveragingCommand(app);
  finwing::cli::AddCartFinCommand(app);
  finwing::cli::AddTunnelCommand(app);
  finwing::cli::AddTrimCommand(app);
  finwing::cli::AddKeysCommand(app);
  // CLI11 answers an unknown subcommand with "A subcommand is required";
  // name the word instead.
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known += (known.empty() ? "" : ", ") + sub->get_name();
      found = found || sub->get_name() == argv[1];
    }
    if (!found) {
      std::cerr << "finwing: unknown subcommand '" << argv[1]
                << "' (known: " << known << ")\n";
      return static_cast<int>(CLI::ExitCodes::ExtrasError);
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const finwing::assets::Interrupted& e) {
    std::cerr << "finwing: " << e.what() << "\n";
    return 128 + e.signal();  // as a shell reports a job a signal ended
  } catch (const finwing::ConfigError& e) {
    std::cerr << "finwing: " << e.what() << "\n";
    return 1;
  } catch (const finwing::SimulationError& e) {
    std::cerr << "finwing: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "finwing: " << e.what() << "\n";
    return 1;
  }
  return 0;
} catch (const std::exception& e) {
  // Setting up the commands or reporting an error failed.
  std::cerr << "finwing: " << e.what() << "\n";
  return 1;
}
