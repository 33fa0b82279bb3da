// finwing plot DIR [--sweep DIR] [--out DIR]: the figures of Ch. 4 from a
// `finwing optimize` folder (scripts/plots/plot_sweep.py, matplotlib).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "runner/output/paths.h"
#include "runner/output/plot.h"
#include "runner/output/validators.h"

namespace finwing::cli {
namespace {

struct PlotOptions {
  std::string dir, sweep, out;
};

void PlotCommand(const PlotOptions& o) {
  std::vector<std::string> args{o.dir};
  if (!o.sweep.empty()) args.insert(args.end(), {"--sweep", o.sweep});
  if (!o.out.empty()) args.insert(args.end(), {"--out", o.out});
  try {
    output::RunPlot("plot_sweep.py", args);
  } catch (const std::runtime_error&) {
    throw std::runtime_error(
        "finwing plot: " + output::PlotScript("plot_sweep.py") + " failed");
  }
}

}  // namespace

void AddPlotCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("plot", "Figures of a gait optimization (PNG)");
  auto o = std::make_shared<PlotOptions>();
  cmd->add_option("dir", o->dir, "The --out folder of finwing optimize")
      ->required()
      ->check(output::TextCheck(
          [](const std::string& dir) {
            std::error_code ec;
            return std::filesystem::is_directory(dir, ec);
          },
          [](const std::string& dir) {
            return dir +
                   ": no such folder (give the --out folder of finwing "
                   "optimize)";
          }));
  cmd->add_option("--sweep", o->sweep,
                  "The sweep folder (default: from "
                  "linear_fits.json)");
  cmd->add_option("--out", o->out, "Folder for the PNGs (default DIR/plots)");
  cmd->callback([o] { PlotCommand(*o); });
}

}  // namespace finwing::cli
