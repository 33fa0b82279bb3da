// finwing tunnel MODEL --alpha-deg A --re R --freq-hz F --out DIR: the
// wind-tunnel campaign of Sec. 5.2 (Figs. 5.6-5.11), resumable and parallel,
// see runner/tunnel/tunnel_sweep.h.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>

#include "plugins/config/number_text.h"
#include "runner/output/plot.h"
#include "runner/output/validators.h"
#include "runner/tunnel/tunnel_sweep.h"

namespace finwing::cli {
namespace {

struct TunnelCli {
  tunnel::TunnelOptions options;
  bool quiet = false;
  bool no_plots = false;
};

void TunnelCommand(TunnelCli& c) {
  auto& o = c.options;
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
  auto& o = c->options;
  cmd->add_option("model", o.model, "Ornithopter model (MJCF with a balance)")
      ->required();
  cmd->add_option("--alpha-deg", o.alpha_deg,
                  "Angles of attack [deg]: start:stop:count or a list "
                  "(0:50:11)");
  cmd->add_option("--re", o.re,
                  "Reynolds numbers U c / nu (6600,13000,21000, Table 5.2)");
  cmd->add_option("--freq-hz", o.freq_hz,
                  "Flapping frequencies [Hz], 0 = held still (0,7,12,15)");
  cmd->add_option("--out", o.out, "Output folder")
      ->required()
      ->check(output::TextCheck(
          [](const std::string& text) { return !text.empty(); },
          [](const std::string&) { return "--out: a folder is required"; }));
  cmd->add_option("--threads", o.threads, "Worker threads (0: all cores)")
      ->check(output::ThreadsCheck());
  cmd->add_option("--settle-periods", o.settings.settle_periods,
                  "Periods discarded as transient (2)")
      ->check(output::WholeNumberInRange("--settle-periods", 0, 1000));
  cmd->add_option("--periods", o.settings.periods, "Periods averaged (3)")
      ->check(output::WholeNumberInRange("--periods", 1, 1000));
  cmd->add_option("--steps-per-period", o.settings.min_steps,
                  "Time steps per period at least (200)")
      ->check(output::WholeNumberInRange("--steps-per-period", 8, 1000000));
  cmd->add_option("--hold-period", o.settings.hold_period,
                  "Averaging window length at f = 0 [s] (0.05)")
      ->check(output::NumberCheck(
          [](double v) { return v > 0 && std::isfinite(v); },
          [](double v) {
            return "--hold-period: expected a positive time in s, got " +
                   FormatNumber(v);
          }));
  cmd->add_flag("--no-plots", c->no_plots, "Skip the figures");
  cmd->add_flag("--quiet", c->quiet, "No progress bar");
  cmd->callback([c] { TunnelCommand(*c); });
}

}  // namespace finwing::cli
