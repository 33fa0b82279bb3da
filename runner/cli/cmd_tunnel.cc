// finwing tunnel MODEL --alpha-deg A --re R --freq-hz F --out DIR: the
// wind-tunnel campaign of Sec. 5.2 (Figs. 5.6-5.11), resumable and parallel,
// see runner/tunnel/tunnel_sweep.h.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "runner/output/cli_keys.h"
#include "runner/output/plot.h"
#include "runner/tunnel/tunnel_sweep.h"

namespace finwing::cli {
namespace {

struct TunnelCli {
  tunnel::TunnelOptions options;
  std::shared_ptr<output::KeyTexts> keys = std::make_shared<output::KeyTexts>();
  bool quiet = false;
  bool no_plots = false;
};

void TunnelCommand(TunnelCli& c) {
  auto& o = c.options;
  tunnel::TunnelKeys().Read(*c.keys, &o);
  o.progress = !c.quiet;
  const auto report = tunnel::RunTunnel(o);
  std::cout << "tunnel: " << report.run.points << " points ("
            << report.run.resumed << " from the journal, "
            << report.run.evaluated << " run) in " << report.run.wall_seconds
            << " s with " << report.run.workers << " threads; " << report.ok
            << " ok\n"
            << "  U = Re nu / c and the reduced frequency k = pi f c / U, c "
               "the mean aerodynamic chord;\n"
            << "  C_L, C_D: cycle-averaged lift (normal to the stream) and "
               "drag (along it; < 0 is thrust) / (q S)\n"
            << "  wrote " << o.out << "/tunnel.csv, " << o.out
            << "/fits.json (model (5.1)), " << o.out << "/tunnel.json\n";
  if (!c.no_plots) {
    output::RunPlot("tunnel.py", {o.out});
    std::cout << "  plots " << o.out << "/fig5_6_cl_vs_k.png .. "
              << "fig5_11_drag_to_lift.png\n";
  }
}

}  // namespace

void AddTunnelCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "tunnel",
      "Wind-tunnel sweep of an ornithopter model (Sec. 5.2, eq. 5.1)");
  auto c = std::make_shared<TunnelCli>();
  output::AddKeyOptions(cmd, tunnel::TunnelKeys().decls(), c->keys);
  cmd->add_flag("--no-plots", c->no_plots, "Skip the figures");
  cmd->add_flag("--quiet", c->quiet, "No progress bar");
  cmd->callback([c] { TunnelCommand(*c); });
}

}  // namespace finwing::cli
