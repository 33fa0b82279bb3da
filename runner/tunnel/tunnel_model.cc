#include "runner/tunnel/tunnel_model.h"

#include <cmath>

#include "assets/output_file.h"
#include "models/generator/mjcf_common.h"
#include "plugins/balance/balance_plugin.h"
#include "plugins/config/number_text.h"
#include "plugins/gait/gait.h"
#include "plugins/gait_servo/gait_servo_plugin.h"
#include "plugins/host/simulation.h"
#include "runner/output/provenance.h"
#include "runner/sweep/grid_runner.h"
#include "runner/tunnel/mjcf_text.h"

namespace finwing::tunnel {
namespace {

bool InSubtree(const mjModel* m, int body, int root) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (b == root) return true;
  }
  return false;
}

mjModel* Compile(const std::string& xml, const std::string& label) {
  auto sim = Simulation::FromXml(xml, label);
  return mj_copyModel(nullptr, sim->model());
}

std::string List(const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += (out.empty() ? "" : ",") + FormatNumber(x);
  return out;
}

}  // namespace

TunnelModel::TunnelModel(const std::string& path) : path_(path) {
  auto sim = Simulation::Load(path);
  xml_ = assets::ReadFile(path);
  sha256_ = output::Sha256Hex(xml_);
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
  servo_instance_ = servo.instance_name();
  constexpr int kSamples = 4096;
  const double period = servo.gait().period();
  std::vector<double> mean(servo.joint_ids().size(), 0.0);
  for (int k = 0; k < kSamples; ++k) {
    const auto paths = servo.CoordinatePaths(period * k / kSamples);
    for (size_t j = 0; j < mean.size(); ++j) mean[j] += paths[j].value;
  }
  for (double& v : mean) v /= kSamples;
  rest_ = mean.front();
  auto data = InstanceConfig(xml_, mjcf::kGaitServo, servo_instance_, path);
  for (const auto& key : gait::GaitKeys()) data.erase(key);
  data[gait::kShape] = "sine";
  data[gait::kOmegaHz] = "1";
  data[gait::kAmp] = "0";
  data[gait::kMean] = List(mean);
  servo_config_ = data;
}

TunnelModel::~TunnelModel() {
  for (auto& [re, m] : flapping_) mj_deleteModel(m);
  for (auto& [re, m] : held_) mj_deleteModel(m);
}

void TunnelModel::Prepare(const std::vector<double>& re_values) {
  for (double re : re_values) {
    if (flapping_.count(re)) continue;
    auto medium = InstanceConfig(xml_, mjcf::kMedium, "", path_);
    medium["velocity"] = FormatNumber(Speed(re)) + ",0,0";
    const std::string xml =
        WithInstanceConfig(xml_, mjcf::kMedium, "", medium, path_);
    const std::string label = path_ + " (Re = " + FormatNumber(re) + ")";
    flapping_[re] = Compile(xml, label);
    held_[re] =
        Compile(WithInstanceConfig(xml, mjcf::kGaitServo, servo_instance_,
                                   servo_config_, path_),
                label + ", held");
  }
}

const mjModel* TunnelModel::Find(const std::map<double, mjModel*>& models,
                                 double re) const {
  const auto it = models.find(re);
  if (it == models.end()) {
    throw std::logic_error("TunnelModel: Re " + FormatNumber(re) +
                           " was not prepared");
  }
  return it->second;
}

const mjModel* TunnelModel::Flapping(double re) const {
  return Find(flapping_, re);
}

const mjModel* TunnelModel::Held(double re) const { return Find(held_, re); }

}  // namespace finwing::tunnel
