// finwing compare MODEL_OR_MORPHOLOGY [--gait ...] [--duration S] [--out DIR]
// Runs the plugin model and the independent analytic model on the same fish
// and gait and reports how far apart they are (docs/analytic.md).
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "runner/compare/compare_outputs.h"
#include "runner/output/validators.h"

namespace finwing::cli {

void AddCompareCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "compare", "Compare the plugin model with the analytic model");
  struct Options {
    compare::ComparisonSettings settings;
    double timestep = std::nan("");  // NaN: the time-step policy
    bool no_diagnose = false;
  };
  auto o = std::make_shared<Options>();
  compare::ComparisonSettings& s = o->settings;
  compare::CompareSettings& m = s.models;
  cmd->add_option("model", s.fish,
                  "MJCF fish made by `finwing model fish`, a morphology "
                  "TOML or a preset (text, appendix, carangiform, "
                  "anguilliform)")
      ->required();
  cmd->add_option("--gait", s.gait,
                  "Gait keys key=value (repeatable): omega_hz, amp_deg, "
                  "phase_deg, wave_deg, mean_deg, shape, ...")
      ->expected(1, -1);
  cmd->add_option("--duration", m.duration, "Simulated time [s] (30)");
  cmd->add_option(
      "--average-from", m.average_from,
      "Mean speed over the whole gait periods in t >= this [s] (10)");
  cmd->add_option("--initial-speed", m.initial_speed,
                  "Initial forward speed [m/s] (0.3)")
      ->check(output::NumberCheck(
          [](double v) { return v >= 0 && std::isfinite(v); },
          "--initial-speed: expected a value in [0, inf) m/s"));
  cmd->add_option(
      "--timestep", o->timestep,
      "Plugin model time step [s] (the time-step policy, docs/timestep.md)");
  cmd->add_option("--rtol", m.rtol,
                  "Analytic model: Dormand-Prince relative tolerance (1e-9)")
      ->check(output::NumberCheck(
          [](double v) { return v > 0 && v < 1; },
          [](double v) {
            return "--rtol: expected a value in (0, 1), got " +
                   std::to_string(v);
          }));
  cmd->add_option("--atol", m.atol,
                  "Analytic model: Dormand-Prince absolute tolerance (1e-10)")
      ->check(output::NumberCheck(
          [](double v) { return v > 0; },
          [](double v) {
            return "--atol: expected a value in (0, inf), got " +
                   std::to_string(v);
          }));
  cmd->add_option("--reference", m.reference,
                  "Also run a third model: mujoco-ellipsoid");
  cmd->add_option("--out", s.out,
                  "Output folder for compare.json, trajectories.csv, "
                  "compare.png");
  cmd->add_flag("--timing", s.timing, "Print the wall time of each model");
  cmd->add_flag("--strict", s.strict,
                "Exit with an error when the models disagree");
  cmd->add_flag("--no-diagnose", o->no_diagnose,
                "Do not rerun the models to tell which one drifts");
  cmd->callback([o] {
    if (!std::isnan(o->timestep)) o->settings.models.timestep = o->timestep;
    o->settings.models.diagnose = !o->no_diagnose;
    compare::RunComparison(o->settings, std::cout);
  });
}

}  // namespace finwing::cli
