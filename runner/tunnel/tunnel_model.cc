#include "runner/tunnel/tunnel_model.h"

#include <cmath>

#include "assets/output_file.h"
#include "plugins/balance/balance_plugin.h"
#include "plugins/config/number_text.h"
#include "plugins/gait/gait.h"
#include "plugins/gait_servo/gait_servo_plugin.h"
#include "plugins/host/simulation.h"
#include "runner/output/provenance.h"
#include "runner/sweep/grid_runner.h"

namespace finwing::tunnel {
namespace {

bool InSubtree(const mjModel* m, int body, int root) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (b == root) return true;
  }
  return false;
}

std::string List(const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += (out.empty() ? "" : ",") + FormatNumber(x);
  return out;
}

}  // namespace

TunnelModel::TunnelModel(const std::string& path) : path_(path) {
  auto sim = Simulation::Load(path);
  sha256_ = output::Sha256Hex(assets::ReadFile(path));
  const auto balances = sim->plugins().All<BalancePlugin>();
  if (balances.size() != 1) {
    throw ConfigError(path +
                      ": the tunnel needs exactly one balance plugin "
                      "(an instance of finwing.balance) at the "
                      "mount; found " +
                      std::to_string(balances.size()) +
                      " (make the model with `finwing model ornithopter`)");
  }
  const auto servos = sim->plugins().All<GaitServoPlugin>();
  if (servos.size() != 1) {
    throw ConfigError(path +
                      ": the tunnel needs exactly one gait_servo "
                      "plugin to flap the wings; found " +
                      std::to_string(servos.size()));
  }
  const BalancePlugin& balance = *balances[0];
  const Medium& medium = sim->plugins().medium(path);
  if (std::isnan(medium.viscosity)) {
    throw ConfigError(path +
                      ": the finwing.medium instance has no "
                      "viscosity; U = Re nu / c needs it");
  }
  area_ = balance.area();
  chord_ = balance.chord();
  density_ = medium.density;
  viscosity_ = medium.viscosity;
  alpha_min_ = balance.alpha_min();
  alpha_max_ = balance.alpha_max();
  const mjModel* m = sim->model();
  for (int b = 1; b < m->nbody; ++b) {
    if (InSubtree(m, b, balance.model_body())) mass_ += m->body_mass[b];
  }
  // The held wings rest at the time-mean of their path (the Fourier mean,
  // exact by the rectangle rule over one period).
  const GaitServoPlugin& servo = *servos[0];
  constexpr int kSamples = 4096;
  const double period = servo.gait().period();
  std::vector<double> mean(servo.joint_ids().size(), 0.0);
  for (int k = 0; k < kSamples; ++k) {
    const auto paths = servo.CoordinatePaths(period * k / kSamples);
    for (size_t j = 0; j < mean.size(); ++j) mean[j] += paths[j].value;
  }
  for (double& v : mean) v /= kSamples;
  rest_ = mean.front();
  held_gait_ = {{gait::kShape, "sine"},
                {gait::kOmegaHz, "1"},
                {gait::kAmp, "0"},
                {gait::kMean, List(mean)}};
  model_ = mj_copyModel(nullptr, m);
}

TunnelModel::~TunnelModel() { mj_deleteModel(model_); }

}  // namespace finwing::tunnel
