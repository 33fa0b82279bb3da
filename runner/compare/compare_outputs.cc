#include "runner/compare/compare_outputs.h"

#include <cmath>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "assets/interrupt.h"
#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "runner/output/plot.h"
#include "runner/output/provenance.h"

namespace finwing::compare {
namespace {

void WriteTrajectories(const CompareResult& r, const std::string& path) {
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

void PrintResult(const ComparisonSettings& settings, const CompareResult& r,
                 std::ostream& report) {
  report << settings.fish << ": " << r.gait << "\n"
         << "  mean speed: plugin " << r.plugin.mean_speed << " m/s, analytic "
         << r.analytic.mean_speed << " m/s, rel. error " << r.mean_speed_rel_err
         << "\n"
         << "  max nose distance " << r.max_position_err_bl << " l0 (tolerance "
         << r.acceptance.position_tolerance_bl
         << " l0: " << r.acceptance.distance_swum_bl
         << " l0 swum), max heading difference " << r.max_heading_err_rad
         << " rad, mass matrix rel. error " << r.mass_matrix_max_rel_err
         << "\n  plugin model: " << r.plugin.steps << " steps of "
         << run::DescribeTimesteps(r.plugin.timesteps) << "; "
         << r.plugin.split_steps << " in parts at force-law kinks\n  "
         << r.verdict << "\n";
  if (r.reference) {
    report << "  reference " << r.reference->name << ": mean speed "
           << r.reference->mean_speed << " m/s ("
           << 100 * r.reference->mean_speed_rel_err
           << " % from the analytic model), max nose distance "
           << r.reference->max_position_err_bl << " l0\n";
  }
  if (settings.timing) {
    report << "  wall time: plugin model " << r.plugin.wall_seconds << " s ("
           << r.plugin.steps << " steps), analytic model "
           << r.analytic.wall_seconds << " s (" << r.analytic.steps
           << " adaptive steps, " << r.analytic.rhs_evaluations
           << " evaluations); CPU time: plugin " << r.cpu_seconds_plugin
           << " s, analytic " << r.cpu_seconds_analytic << " s\n";
  }
}

// compare.json: where the numbers came from, then the results.
std::string CompareJson(const ComparisonSettings& settings,
                        const FishSource& fish, const CompareResult& r,
                        bool plotted) {
  const CompareSettings& m = settings.models;
  nlohmann::json j;
  j["provenance"] = output::Provenance();
  j["model"] = {{"source", settings.fish},
                {"sha256", output::Sha256Hex(fish.model_xml)},
                {"morphology", fish.morphology.ToConfigString()}};
  j["gait"] = r.gait;
  j["settings"] = {
      {"duration", m.duration},
      {"average_from", m.average_from},
      {"initial_speed", m.initial_speed},
      {"plugin_timestep", r.plugin.timesteps.back().choice.timestep},
      {"analytic_rtol", m.rtol},
      {"analytic_atol", m.atol}};
  j.update(ModelsJson(r));
  j["files"] = {{"trajectories", "trajectories.csv"},
                {"plot", plotted ? nlohmann::json("compare.png")
                                 : nlohmann::json(nullptr)}};
  return j.dump(2) + "\n";
}

}  // namespace

nlohmann::json TolerancesJson() {
  return {
      {"rule", Tolerances::Describe()},
      {"mean_speed_rel_err", Tolerances::kMeanSpeedRel},
      {"max_heading_err_rad", Tolerances::kHeadingRad},
      {"max_position_err_bl_floor", Tolerances::kPositionFloorBl},
      {"max_position_err_per_distance_swum", Tolerances::kPositionPerDistance}};
}

nlohmann::json AcceptanceJson(const Acceptance& a) {
  nlohmann::json tolerances = TolerancesJson();
  tolerances["max_position_err_bl"] = a.position_tolerance_bl;
  return {{"distance_swum_bl", a.distance_swum_bl},
          {"tolerances", tolerances},
          {"within",
           {{"mean_speed_rel_err", a.mean_speed},
            {"max_position_err_bl", a.position},
            {"max_heading_err_rad", a.heading}}},
          {"agree", a.agree()}};
}

nlohmann::json ModelsJson(const CompareResult& r) {
  nlohmann::json j;
  j["mean_speed_plugin"] = r.plugin.mean_speed;
  j["mean_speed_analytic"] = r.analytic.mean_speed;
  j["mean_speed_rel_err"] = r.mean_speed_rel_err;
  j["max_position_err_bl"] = r.max_position_err_bl;
  j["max_heading_err_rad"] = r.max_heading_err_rad;
  j["mass_matrix_max_rel_err"] = r.mass_matrix_max_rel_err;
  j["turn_rate_plugin"] = r.plugin.turn_rate;
  j["turn_rate_analytic"] = r.analytic.turn_rate;
  j["max_tracking_error_plugin_rad"] = r.max_tracking_error;
  j.update(AcceptanceJson(r.acceptance));
  j["verdict"] = r.verdict;
  j["wall_seconds_plugin"] = r.plugin.wall_seconds;
  j["wall_seconds_analytic"] = r.analytic.wall_seconds;
  j["cpu_seconds_plugin"] = r.cpu_seconds_plugin;
  j["cpu_seconds_analytic"] = r.cpu_seconds_analytic;
  j["analytic_steps"] = r.analytic.steps;
  j["analytic_rhs_evaluations"] = r.analytic.rhs_evaluations;
  if (r.reference) {
    const ReferenceResult& ref = *r.reference;
    j["reference"] = {
        {"name", ref.name},
        {"mean_speed", ref.mean_speed},
        {"mean_speed_rel_err_vs_analytic", ref.mean_speed_rel_err},
        {"max_position_err_bl_vs_analytic", ref.max_position_err_bl},
        {"max_heading_err_rad_vs_analytic", ref.max_heading_err_rad},
        {"wall_seconds", ref.wall_seconds}};
  }
  return j;
}

CompareResult RunComparison(const ComparisonSettings& settings,
                            std::ostream& report) {
  // From the start, so that a signal while the fish loads stops the plugin
  // model at its first step.
  std::optional<assets::InterruptScope> interrupt_scope(std::in_place);
  FishSource fish = LoadFish(settings.fish);
  CompareSettings models = settings.models;
  models.gait = ParsePairs(settings.gait, "--gait");
  // Removed again if the comparison fails, so no empty folder stays.
  std::optional<assets::OutputFolder> folder;
  if (!settings.out.empty()) folder.emplace(settings.out);
  models.interruptible = true;
  CompareResult r;
  try {
    r = Compare(fish, models);
  } catch (const assets::Interrupted& e) {
    throw assets::Interrupted(
        std::string(e.what()) +
            "; nothing kept (the comparison needs both whole runs)",
        e.signal());
  }
  interrupt_scope.reset();  // the outputs below take no time
  PrintResult(settings, r, report);
  if (!settings.out.empty()) {
    const std::string& out = settings.out;
    WriteTrajectories(r, out + "/trajectories.csv");
    const bool plotted = Plot(out, settings.fish);
    assets::WriteFileAtomically(out + "/compare.json",
                                CompareJson(settings, fish, r, plotted));
    report << "  wrote " << out << "/compare.json, trajectories.csv"
           << (plotted ? ", compare.png" : "") << "\n";
    folder->Keep();
  }
  if (settings.strict && !r.acceptance.agree()) {
    throw ConfigError("compare --strict: the models disagree beyond tolerance");
  }
  return r;
}

}  // namespace finwing::compare
