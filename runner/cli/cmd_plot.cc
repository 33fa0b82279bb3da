// finwing plot DIR [--sweep DIR] [--out DIR]: the figures of Ch. 4 from a
// `finwing optimize` folder (scripts/plot_sweep.py, Debian's matplotlib).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "plugins/config/config.h"
#include "runner/cli/commands.h"

namespace finwing::cli {
namespace {

namespace fs = std::filesystem;

struct PlotOptions {
  std::string dir, sweep, out;
};

// $FINWING_SCRIPTS, the install prefix, or the source tree.
std::string PlotScript() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("FINWING_SCRIPTS"))
    candidates.push_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec).parent_path();
  candidates.push_back(exe / "../share/finwing/scripts");
  candidates.push_back(fs::path(FINWING_SOURCE_DIR) / "scripts");
  for (const auto& dir : candidates) {
    const fs::path p = dir / "plot_sweep.py";
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  throw ConfigError(
      "finwing plot: cannot find plot_sweep.py (set "
      "FINWING_SCRIPTS to the scripts folder)");
}

void PlotCommand(const PlotOptions& o) {
  std::error_code ec;
  if (!fs::is_directory(o.dir, ec)) {
    throw ConfigError(o.dir +
                      ": no such folder (give the --out folder of "
                      "finwing optimize)");
  }
  const char* python = FINWING_PYTHON;
  if (::access(python, X_OK) != 0) {
    throw ConfigError(std::string("finwing plot: ") + python +
                      " is missing (scripts/install-deps.sh creates it with "
                      "matplotlib)");
  }
  const std::string script = PlotScript();
  std::vector<std::string> args{python, script, o.dir};
  if (!o.sweep.empty()) args.insert(args.end(), {"--sweep", o.sweep});
  if (!o.out.empty()) args.insert(args.end(), {"--out", o.out});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execv(python, argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("finwing plot: " + script + " failed");
  }
}

}  // namespace

void AddPlotCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("plot", "Figures of a gait optimization (PNG)");
  auto o = std::make_shared<PlotOptions>();
  cmd->add_option("dir", o->dir, "The --out folder of finwing optimize")
      ->required();
  cmd->add_option("--sweep", o->sweep,
                  "The sweep folder (default: from "
                  "linear_fits.json)");
  cmd->add_option("--out", o->out, "Folder for the PNGs (default DIR/plots)");
  cmd->callback([o] { PlotCommand(*o); });
}

}  // namespace finwing::cli
