// finwing compare MODEL_OR_MORPHOLOGY [--gait ...] [--duration S] [--out DIR]
// Runs the plugin model and the independent analytic model on the same fish
// and gait and reports how far apart they are (docs/analytic.md).
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "assets/output_file.h"
#include "runner/cli/commands.h"
#include "runner/compare/compare.h"
#include "runner/output/plot.h"
#include "runner/output/provenance.h"

namespace finwing::cli {
namespace {

struct CompareOptions {
  std::string model;
  std::vector<std::string> gait;
  double duration = 30;
  double average_from = 10;
  double initial_speed = 0.3;
  double timestep = std::nan("");  // NaN: the model's
  double rtol = 1e-9;
  double atol = 1e-10;
  std::string reference;
  std::string out;
  bool timing = false;
  bool strict = false;
  bool no_diagnose = false;
};

void WriteTrajectories(const compare::CompareResult& r,
                       const std::string& path) {
  assets::OutputFile f(path);
  auto& os = f.stream();
  os.precision(12);
  os << "t,x_plugin,y_plugin,theta_plugin,x_analytic,y_analytic,"
        "theta_analytic";
  if (r.reference) os << ",x_reference,y_reference,theta_reference";
  os << "\n";
  for (const auto& row : r.rows) {
    os << row.t;
    for (int i = 0; i < 3; ++i) os << "," << row.plugin[i];
    for (int i = 0; i < 3; ++i) os << "," << row.analytic[i];
    if (r.reference) {
      for (int i = 0; i < 3; ++i) {
        os << "," << (row.reference ? (*row.reference)[i] : std::nan(""));
      }
    }
    os << "\n";
  }
  f.Commit();
}

// The plot is made by scripts/plots/compare.py (python3-matplotlib); a
// missing plot is reported, the other outputs stand.
bool Plot(const std::string& out_dir, const std::string& label) {
  try {
    output::RunPlot("compare.py", {out_dir + "/trajectories.csv",
                                   out_dir + "/compare.png", label});
  } catch (const std::runtime_error& e) {
    std::cerr << "finwing compare: the plot was not written: " << e.what()
              << "\n";
    return false;
  }
  return true;
}

void RunCompare(const CompareOptions& o) {
  if (!(o.rtol > 0 && o.rtol < 1)) {
    throw ConfigError("--rtol: expected a value in (0, 1), got " +
                      std::to_string(o.rtol));
  }
  if (!(o.atol > 0)) {
    throw ConfigError("--atol: expected a value in (0, inf), got " +
                      std::to_string(o.atol));
  }
  if (!(o.initial_speed >= 0) || !std::isfinite(o.initial_speed)) {
    throw ConfigError("--initial-speed: expected a value in [0, inf) m/s");
  }
  compare::FishSource fish = compare::LoadFish(o.model);
  compare::CompareSettings s;
  s.duration = o.duration;
  s.average_from = o.average_from;
  s.initial_speed = o.initial_speed;
  s.gait = ParsePairs(o.gait, "--gait");
  if (!std::isnan(o.timestep)) s.timestep = o.timestep;
  s.rtol = o.rtol;
  s.atol = o.atol;
  s.reference = o.reference;
  s.diagnose = !o.no_diagnose;
  // Removed again if the comparison fails, so no empty folder stays.
  std::optional<assets::OutputFolder> folder;
  if (!o.out.empty()) folder.emplace(o.out);
  const compare::CompareResult r = compare::Compare(fish, s);
  std::cout << o.model << ": " << r.gait << "\n"
            << "  mean speed: plugin " << r.plugin.mean_speed
            << " m/s, analytic " << r.analytic.mean_speed << " m/s, rel. error "
            << r.mean_speed_rel_err << "\n"
            << "  max nose distance " << r.max_position_err_bl
            << " l0, max heading difference " << r.max_heading_err_rad
            << " rad, mass matrix rel. error " << r.mass_matrix_max_rel_err
            << "\n  " << r.verdict << "\n";
  if (r.reference) {
    std::cout << "  reference " << r.reference->name << ": mean speed "
              << r.reference->mean_speed << " m/s ("
              << 100 * r.reference->mean_speed_rel_err
              << " % from the analytic model), max nose distance "
              << r.reference->max_position_err_bl << " l0\n";
  }
  if (o.timing) {
    std::cout << "  wall time: plugin model " << r.plugin.wall_seconds << " s ("
              << r.plugin.steps << " steps of "
              << r.plugin.sim_time / r.plugin.steps << " s), analytic model "
              << r.analytic.wall_seconds << " s (" << r.analytic.steps
              << " adaptive steps, " << r.analytic.rhs_evaluations
              << " evaluations); CPU time: plugin " << r.cpu_seconds_plugin
              << " s, analytic " << r.cpu_seconds_analytic << " s\n";
  }
  if (!o.out.empty()) {
    WriteTrajectories(r, o.out + "/trajectories.csv");
    const bool plotted = Plot(o.out, o.model);
    nlohmann::json j;
    j["provenance"] = output::Provenance();
    j["model"] = {{"source", o.model},
                  {"sha256", output::Sha256Hex(fish.model_xml)},
                  {"morphology", fish.morphology.ToConfigString()}};
    j["gait"] = r.gait;
    j["settings"] = {{"duration", o.duration},
                     {"average_from", o.average_from},
                     {"initial_speed", o.initial_speed},
                     {"plugin_timestep", fish.sim->timestep()},
                     {"analytic_rtol", o.rtol},
                     {"analytic_atol", o.atol}};
    j["mean_speed_plugin"] = r.plugin.mean_speed;
    j["mean_speed_analytic"] = r.analytic.mean_speed;
    j["mean_speed_rel_err"] = r.mean_speed_rel_err;
    j["max_position_err_bl"] = r.max_position_err_bl;
    j["max_heading_err_rad"] = r.max_heading_err_rad;
    j["mass_matrix_max_rel_err"] = r.mass_matrix_max_rel_err;
    j["turn_rate_plugin"] = r.plugin.turn_rate;
    j["turn_rate_analytic"] = r.analytic.turn_rate;
    j["max_tracking_error_plugin_rad"] = r.max_tracking_error;
    j["tolerances"] = {{"mean_speed_rel_err", compare::kMeanSpeedTolerance},
                       {"max_position_err_bl", compare::kPositionTolerance},
                       {"max_heading_err_rad", compare::kHeadingTolerance}};
    j["agree"] = r.agree;
    j["verdict"] = r.verdict;
    j["wall_seconds_plugin"] = r.plugin.wall_seconds;
    j["wall_seconds_analytic"] = r.analytic.wall_seconds;
    j["cpu_seconds_plugin"] = r.cpu_seconds_plugin;
    j["cpu_seconds_analytic"] = r.cpu_seconds_analytic;
    j["analytic_steps"] = r.analytic.steps;
    j["analytic_rhs_evaluations"] = r.analytic.rhs_evaluations;
    if (r.reference) {
      j["reference"] = {
          {"name", r.reference->name},
          {"mean_speed", r.reference->mean_speed},
          {"mean_speed_rel_err_vs_analytic", r.reference->mean_speed_rel_err},
          {"max_position_err_bl_vs_analytic", r.reference->max_position_err_bl},
          {"max_heading_err_rad_vs_analytic", r.reference->max_heading_err_rad},
          {"wall_seconds", r.reference->wall_seconds}};
    }
    j["files"] = {{"trajectories", "trajectories.csv"},
                  {"plot", plotted ? nlohmann::json("compare.png")
                                   : nlohmann::json(nullptr)}};
    assets::WriteFileAtomically(o.out + "/compare.json", j.dump(2) + "\n");
    std::cout << "  wrote " << o.out << "/compare.json, trajectories.csv"
              << (plotted ? ", compare.png" : "") << "\n";
    folder->Keep();
  }
  if (o.strict && !r.agree) {
    throw ConfigError("compare --strict: the models disagree beyond tolerance");
  }
}

}  // namespace

void AddCompareCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "compare", "Compare the plugin model with the analytic model");
  auto o = std::make_shared<CompareOptions>();
  cmd->add_option("model", o->model,
                  "MJCF fish made by `finwing model fish`, a morphology "
                  "TOML or a preset (text, appendix, carangiform, "
                  "anguilliform)")
      ->required();
  cmd->add_option("--gait", o->gait,
                  "Gait keys key=value (repeatable): omega_hz, amp_deg, "
                  "phase_deg, wave_deg, mean_deg, shape, ...")
      ->expected(1, -1);
  cmd->add_option("--duration", o->duration, "Simulated time [s] (30)");
  cmd->add_option("--average-from", o->average_from,
                  "Mean speed over t >= this [s] (10)");
  cmd->add_option("--initial-speed", o->initial_speed,
                  "Initial forward speed [m/s] (0.3)");
  cmd->add_option("--timestep", o->timestep,
                  "Plugin model time step [s] (model's)");
  cmd->add_option("--rtol", o->rtol,
                  "Analytic model: Dormand-Prince relative tolerance (1e-9)");
  cmd->add_option("--atol", o->atol,
                  "Analytic model: Dormand-Prince absolute tolerance (1e-10)");
  cmd->add_option("--reference", o->reference,
                  "Also run a third model: mujoco-ellipsoid");
  cmd->add_option("--out", o->out,
                  "Output folder for compare.json, trajectories.csv, "
                  "compare.png");
  cmd->add_flag("--timing", o->timing, "Print the wall time of each model");
  cmd->add_flag("--strict", o->strict,
                "Exit with an error when the models disagree");
  cmd->add_flag("--no-diagnose", o->no_diagnose,
                "Do not rerun the models to tell which one drifts");
  cmd->callback([o] { RunCompare(*o); });
}

}  // namespace finwing::cli
