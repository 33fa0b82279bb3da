// finwing phase-sweep MODEL --joint theta --phase-deg -180:180:13: sweeps the
// phase of one prescribed joint and writes the net forces per period (Fig.
// 3.10 for the Table 3.2 foil) to CSV and a plot.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "runner/output/validators.h"
#include "runner/run/phase_sweep.h"

namespace finwing::cli {

void AddPhaseSweepCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "phase-sweep",
      "Net forces per period against the phase of one joint (Fig. 3.10)");
  struct Options {
    run::PhaseSweepSettings settings;
    bool no_plot = false;
  };
  auto o = std::make_shared<Options>();
  run::PhaseSweepSettings& s = o->settings;
  cmd->add_option("model", s.model, "MJCF model with a gait servo")->required();
  cmd->add_option("--joint", s.joint, "Prescribed joint whose phase varies");
  // Parsed once, as CLI11 reads it (ParseValueList throws ConfigError).
  cmd->add_option_function<std::string>(
      "--phase-deg",
      [o](const std::string& text) {
        o->settings.phases_deg = run::ParseValueList(text, "--phase-deg");
      },
      "Phases phi of (3.22) [deg]: start:stop:count or a list");
  cmd->add_option("--periods", s.periods, "Full periods per phase (5)")
      ->check(output::NumberCheck([](double v) { return v >= 1; },
                                  "--periods: expected >= 1"));
  cmd->add_option("--gait", s.gait, "Other gait overrides key=value")
      ->expected(1, -1);
  cmd->add_option("--out", s.out, "Output folder")->required();
  cmd->add_flag("--no-plots", o->no_plot, "CSV only");
  cmd->callback([o] {
    if (o->settings.phases_deg.empty()) {
      o->settings.phases_deg =
          run::ParseValueList("-180:180:25", "--phase-deg");
    }
    o->settings.plot = !o->no_plot;
    run::RunPhaseSweep(o->settings, std::cout);
  });
}

}  // namespace finwing::cli
