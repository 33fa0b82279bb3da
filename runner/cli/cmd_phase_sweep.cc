// finwing phase-sweep MODEL --joint theta --phase-deg -180:180:13: sweeps the
// phase of one prescribed joint and writes the net forces per period (Fig.
// 3.10 for the Table 3.2 foil) to CSV and a plot.
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "runner/cli/commands.h"
#include "runner/output/plot.h"
#include "runner/output/provenance.h"
#include "runner/run/gait_run.h"

namespace finwing::cli {
namespace {

struct Options {
  std::string model;
  std::string joint = "theta";
  std::string phases = "-180:180:25";
  double periods = 5;
  std::vector<std::string> gait;
  std::string out;
  bool no_plot = false;
};

// "a:b:n" (n values from a to b) or "a,b,c".
std::vector<double> ParseValues(const std::string& text,
                                const std::string& option) {
  std::vector<double> out;
  const auto parts = SplitList(text, ':');
  if (parts.size() == 3) {
    const auto a = ParseNumber(parts[0], false),
               b = ParseNumber(parts[1], false);
    const auto n = ParseNumber(parts[2], false);
    if (!a || !b || !n || *n < 1 || *n != std::floor(*n) || *n > 100000) {
      throw ConfigError(option +
                        ": expected start:stop:count with count >= 1, "
                        "got '" +
                        text + "'");
    }
    for (int i = 0; i < *n; ++i) {
      out.push_back(*n == 1 ? *a : *a + (*b - *a) * i / (*n - 1));
    }
    return out;
  }
  for (const auto& item : SplitList(text)) {
    const auto v = ParseNumber(item, false);
    if (!v) {
      throw ConfigError(option + ": '" + item + "' is not a number");
    }
    out.push_back(*v);
  }
  if (out.empty()) throw ConfigError(option + ": no values");
  return out;
}

void Run(const Options& o) {
  if (!(o.periods >= 1)) throw ConfigError("--periods: expected >= 1");
  const auto phases = ParseValues(o.phases, "--phase-deg");
  assets::OutputFolder folder(o.out);
  std::ostringstream csv, series;
  csv << "phi_deg,psi_deg,impulse_x_per_period,impulse_y_per_period,"
         "max_abs_period_impulse_y\n";
  series << "phi_deg,t,impulse_x,impulse_y\n";
  for (double phi : phases) {
    auto sim = Simulation::Load(o.model);
    auto servos = sim->plugins().All<GaitServoPlugin>();
    if (servos.empty()) {
      throw ConfigError(o.model + ": the model has no gait_servo plugin");
    }
    GaitServoPlugin* servo = servos[0];
    auto overrides = ParsePairs(o.gait, "--gait");
    if (overrides.count("phase_deg")) {
      throw ConfigError("--gait: phase_deg is what --phase-deg sweeps");
    }
    if (!overrides.empty()) servo->SetGait(overrides, "--gait");
    const mjModel* m = sim->model();
    const int joint = mj_name2id(m, mjOBJ_JOINT, o.joint.c_str());
    const auto& ids = servo->joint_ids();
    const auto it = std::find(ids.begin(), ids.end(), joint);
    if (it == ids.end()) {
      throw ConfigError("--joint: '" + o.joint +
                        "' is not one of the servo's joints");
    }
    // (3.22) writes a cos(t + phi); the servo's path is mean - A cos(W t +
    // psi), so psi = phi + 180 deg.
    std::vector<double> psi_deg;
    for (double p : servo->gait().phase)
      psi_deg.push_back(p * 180 / std::numbers::pi);
    psi_deg[it - ids.begin()] = phi + 180;
    std::string list;
    for (double p : psi_deg)
      list += (list.empty() ? "" : ",") + std::to_string(p);
    run::RunSettings s;
    s.gait = overrides;
    s.gait["phase_deg"] = list;
    s.gait_origin = "--phase-deg";
    const double T = servo->gait().period();
    s.duration = o.periods * T + 0.5 * sim->timestep();
    s.average_from = 0;
    s.sample_interval = T / 40;
    run::GaitRun run(*sim, s);
    const run::RunSummary r = run.Run();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double worst_y = 0;
    for (const auto& p : r.period_impulses) {
      sum += p;
      worst_y = std::max(worst_y, std::fabs(p.y()));
    }
    sum /= static_cast<double>(r.period_impulses.size());
    csv << phi << "," << phi + 180 << "," << sum.x() << "," << sum.y() << ","
        << worst_y << "\n";
    Eigen::Vector3d cumulative = Eigen::Vector3d::Zero();
    series << phi << ",0,0,0\n";
    for (size_t k = 0; k < r.period_impulses.size(); ++k) {
      cumulative += r.period_impulses[k];
      series << phi << "," << (k + 1) * T << "," << cumulative.x() << ","
             << cumulative.y() << "\n";
    }
    std::cout << "phi = " << phi << " deg: net impulse per period x " << sum.x()
              << ", y " << sum.y() << "\n";
  }
  assets::WriteFileAtomically(o.out + "/phase_sweep.csv", csv.str());
  assets::WriteFileAtomically(o.out + "/phase_sweep_impulses.csv",
                              series.str());
  nlohmann::json j;
  j["provenance"] = output::Provenance();
  j["model"] = {{"file", o.model},
                {"sha256", output::Sha256Hex(assets::ReadFile(o.model))}};
  j["joint"] = o.joint;
  j["phases_deg"] = phases;
  j["periods"] = o.periods;
  j["gait_overrides"] = o.gait;
  j["convention"] = "phi as in (3.22): q = a cos(W t + phi); psi = phi + 180";
  assets::WriteFileAtomically(o.out + "/phase_sweep.json", j.dump(2) + "\n");
  folder.Keep();
  if (!o.no_plot) {
    output::RunPlot("phase_sweep.py", {o.out + "/phase_sweep.csv",
                                       o.out + "/phase_sweep_impulses.csv",
                                       o.out + "/phase_sweep.png"});
  }
  std::cout << "wrote " << o.out << "/phase_sweep.csv"
            << (o.no_plot ? "" : ", phase_sweep.png") << "\n";
}

}  // namespace

void AddPhaseSweepCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "phase-sweep",
      "Net forces per period against the phase of one joint (Fig. 3.10)");
  auto o = std::make_shared<Options>();
  cmd->add_option("model", o->model, "MJCF model with a gait servo")
      ->required();
  cmd->add_option("--joint", o->joint, "Prescribed joint whose phase varies");
  cmd->add_option("--phase-deg", o->phases,
                  "Phases phi of (3.22) [deg]: start:stop:count or a list");
  cmd->add_option("--periods", o->periods, "Full periods per phase (5)");
  cmd->add_option("--gait", o->gait, "Other gait overrides key=value")
      ->expected(1, -1);
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_flag("--no-plot", o->no_plot, "CSV only");
  cmd->callback([o] { Run(*o); });
}

}  // namespace finwing::cli
