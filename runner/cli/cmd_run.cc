// finwing run MODEL [--gait key=value ...] [--duration S] [--out DIR]
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>

#include "runner/run/model_run.h"

namespace finwing::cli {

void AddRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run a model with its gait");
  struct Options {
    run::ModelRunSettings settings;
    double timestep = run::kNaN;  // NaN: the time-step policy
  };
  auto o = std::make_shared<Options>();
  run::ModelRunSettings& s = o->settings;
  cmd->add_option("model", s.model, "MJCF model")->required();
  cmd->add_option(
         "--gait", s.gait,
         "Gait keys key=value (repeatable, several at once): "
         "omega_hz, amp_deg, phase_deg, wave_deg, mean_deg, shape, ...")
      ->expected(1, -1);
  cmd->add_option("--duration", s.run.duration, "Simulated time [s] (30)");
  cmd->add_option("--average-from", s.run.average_from,
                  "Averages over the whole gait periods in t >= this [s] (10)");
  cmd->add_option("--initial-speed", s.run.initial_speed,
                  "Initial forward speed of a fish [m/s] (0.3)");
  cmd->add_option("--timestep", o->timestep,
                  "Time step [s] (the time-step policy, docs/timestep.md)");
  cmd->add_option("--integrator", s.integrator, "rk4 | euler (model's)");
  cmd->add_option("--sample-dt", s.run.sample_interval,
                  "Time-series interval [s] (min(5 ms, period/40))");
  cmd->add_option("--out", s.out,
                  "Output folder for timeseries.csv and summary.json");
  cmd->add_flag("--quiet", s.quiet, "No progress bar");
  cmd->callback([o] {
    if (!std::isnan(o->timestep)) o->settings.run.timestep = o->timestep;
    run::RunModel(o->settings, std::cout);
  });
}

}  // namespace finwing::cli
