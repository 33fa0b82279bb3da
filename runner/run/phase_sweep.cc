#include "runner/run/phase_sweep.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "runner/output/plot.h"
#include "runner/output/provenance.h"
#include "runner/run/gait_run.h"

namespace finwing::run {
namespace {

struct PhaseRun {
  double period = 0;  // [s]
  std::vector<Eigen::Vector3d> period_impulses;
};

// The servo's phases [deg] with the swept joint's at phi. (3.22) writes
// a cos(t + phi); the servo's path is mean - A cos(W t + psi), so psi = phi +
// 180 deg.
std::string PhaseList(const GaitServoPlugin& servo, size_t joint, double phi) {
  std::vector<double> psi_deg;
  for (double p : servo.gait().phase) {
    psi_deg.push_back(p * 180 / std::numbers::pi);
  }
  psi_deg[joint] = phi + 180;
  std::string list;
  for (double p : psi_deg) {
    if (!list.empty()) list += ",";
    list += std::to_string(p);
  }
  return list;
}

// One run of `periods` full periods with the joint's phase at phi.
PhaseRun RunAtPhase(const PhaseSweepSettings& settings, double phi) {
  auto sim = Simulation::Load(settings.model);
  auto servos = sim->plugins().All<GaitServoPlugin>();
  if (servos.empty()) {
    throw ConfigError(settings.model + ": the model has no gait_servo plugin");
  }
  GaitServoPlugin* servo = servos[0];
  auto overrides = ParsePairs(settings.gait, "--gait");
  if (overrides.count("phase_deg")) {
    throw ConfigError("--gait: phase_deg is what --phase-deg sweeps");
  }
  if (!overrides.empty()) servo->SetGait(overrides, "--gait");
  const int joint =
      mj_name2id(sim->model(), mjOBJ_JOINT, settings.joint.c_str());
  const auto& ids = servo->joint_ids();
  const auto it = std::find(ids.begin(), ids.end(), joint);
  if (it == ids.end()) {
    throw ConfigError("--joint: '" + settings.joint +
                      "' is not one of the servo's joints");
  }
  RunSettings s;
  s.gait = overrides;
  s.gait["phase_deg"] =
      PhaseList(*servo, static_cast<size_t>(it - ids.begin()), phi);
  s.gait_origin = "--phase-deg";
  const double T = servo->gait().period();
  s.duration = settings.periods * T + 0.5 * sim->timestep();
  s.average_from = 0;
  s.sample_interval = T / 40;
  GaitRun run(*sim, s);
  return {T, run.Run().period_impulses};
}

void WriteOutputs(const PhaseSweepSettings& settings, const std::string& csv,
                  const std::string& impulses) {
  const std::string& out = settings.out;
  assets::WriteFileAtomically(out + "/phase_sweep.csv", csv);
  assets::WriteFileAtomically(out + "/phase_sweep_impulses.csv", impulses);
  nlohmann::json j;
  j["provenance"] = output::Provenance();
  j["model"] = {
      {"file", settings.model},
      {"sha256", output::Sha256Hex(assets::ReadFile(settings.model))}};
  j["joint"] = settings.joint;
  j["phases_deg"] = settings.phases_deg;
  j["periods"] = settings.periods;
  j["gait_overrides"] = settings.gait;
  j["convention"] = "phi as in (3.22): q = a cos(W t + phi); psi = phi + 180";
  assets::WriteFileAtomically(out + "/phase_sweep.json", j.dump(2) + "\n");
}

}  // namespace

std::vector<double> ParseValueList(const std::string& text,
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
    if (!v) throw ConfigError(option + ": '" + item + "' is not a number");
    out.push_back(*v);
  }
  if (out.empty()) throw ConfigError(option + ": no values");
  return out;
}

void RunPhaseSweep(const PhaseSweepSettings& settings, std::ostream& report) {
  assets::OutputFolder folder(settings.out);
  std::ostringstream csv, impulses;
  csv << "phi_deg,psi_deg,impulse_x_per_period,impulse_y_per_period,"
         "max_abs_period_impulse_y\n";
  impulses << "phi_deg,t,impulse_x,impulse_y\n";
  for (double phi : settings.phases_deg) {
    const PhaseRun r = RunAtPhase(settings, phi);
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
    impulses << phi << ",0,0,0\n";
    for (size_t k = 0; k < r.period_impulses.size(); ++k) {
      cumulative += r.period_impulses[k];
      impulses << phi << "," << (k + 1) * r.period << "," << cumulative.x()
               << "," << cumulative.y() << "\n";
    }
    report << "phi = " << phi << " deg: net impulse per period x " << sum.x()
           << ", y " << sum.y() << "\n";
  }
  WriteOutputs(settings, csv.str(), impulses.str());
  folder.Keep();
  const std::string& out = settings.out;
  if (settings.plot) {
    output::RunPlot("phase_sweep.py", {out + "/phase_sweep.csv",
                                       out + "/phase_sweep_impulses.csv",
                                       out + "/phase_sweep.png"});
  }
  report << "wrote " << out << "/phase_sweep.csv"
         << (settings.plot ? ", phase_sweep.png" : "") << "\n";
}

}  // namespace finwing::run
