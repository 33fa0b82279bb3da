// finwing run MODEL [--gait key=value ...] [--duration S] [--out DIR]
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "assets/output_file.h"
#include "runner/cli/commands.h"
#include "runner/output/progress.h"
#include "runner/output/provenance.h"
#include "runner/run/gait_run.h"
#include "runner/run/run_output.h"

namespace finwing::cli {
namespace {

struct RunOptions {
  std::string model;
  std::vector<std::string> gait;
  double duration = 30;
  double average_from = 10;
  double initial_speed = run::kNaN;
  double timestep = run::kNaN;  // NaN: the model's
  std::string integrator;
  double sample_dt = 0;
  std::string out;
  bool quiet = false;
};

void RunCommand(const RunOptions& o) {
  auto sim = Simulation::Load(o.model);
  run::RunSettings settings;
  settings.duration = o.duration;
  settings.average_from = o.average_from;
  settings.initial_speed = o.initial_speed;
  settings.sample_interval = o.sample_dt;
  settings.gait = ParsePairs(o.gait, "--gait");
  if (!std::isnan(o.timestep)) settings.timestep = o.timestep;
  if (!o.integrator.empty())
    settings.integrator = ParseIntegrator(o.integrator);
  settings.record = !o.out.empty();
  run::GaitRun run(*sim, settings);
  std::optional<assets::OutputFolder> folder;
  if (!o.out.empty()) folder.emplace(o.out);
  output::ProgressBar progress("run", o.duration, "sim s", !o.quiet);
  const run::RunSummary s = run.Run(&progress);
  std::string gait = run.servo()
                         ? run.servo()->gait().ToString(run.servo()->layout())
                         : "(no gait servo)";
  std::cout << o.model << ": " << gait << "\n  " << run::SummaryLine(s) << "\n";
  if (o.out.empty()) return;
  nlohmann::json j;
  j["provenance"] = output::Provenance();
  j["model"] = {{"file", o.model},
                {"sha256", output::Sha256Hex(assets::ReadFile(o.model))}};
  j["gait"] = gait;
  j["settings"] = {
      {"duration", o.duration},
      {"average_from", o.average_from},
      {"timestep", sim->timestep()},
      {"integrator", sim->integrator() == Integrator::kRK4 ? "RK4" : "Euler"}};
  j["summary"] = run::SummaryJson(s);
  for (auto& [k, v] : j["summary"].items()) j[k] = v;
  run::WriteTimeSeriesCsv(run.series(), o.out + "/timeseries.csv");
  assets::WriteFileAtomically(o.out + "/summary.json", j.dump(2) + "\n");
  folder->Keep();
  std::cout << "  wrote " << o.out << "/timeseries.csv, " << o.out
            << "/summary.json\n";
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run a model with its gait");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("model", o->model, "MJCF model")->required();
  cmd->add_option(
         "--gait", o->gait,
         "Gait keys key=value (repeatable, several at once): "
         "omega_hz, amp_deg, phase_deg, wave_deg, mean_deg, shape, ...")
      ->expected(1, -1);
  cmd->add_option("--duration", o->duration, "Simulated time [s] (30)");
  cmd->add_option("--average-from", o->average_from,
                  "Averages over t >= this [s] (10)");
  cmd->add_option("--initial-speed", o->initial_speed,
                  "Initial forward speed of a fish [m/s] (0.3)");
  cmd->add_option("--timestep", o->timestep, "Time step [s] (model's)");
  cmd->add_option("--integrator", o->integrator, "rk4 | euler (model's)");
  cmd->add_option("--sample-dt", o->sample_dt,
                  "Time-series interval [s] (min(5 ms, period/40))");
  cmd->add_option("--out", o->out,
                  "Output folder for timeseries.csv and summary.json");
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  cmd->callback([o] { RunCommand(*o); });
}

}  // namespace finwing::cli
