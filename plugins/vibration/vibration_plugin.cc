#include "plugins/vibration/vibration_plugin.h"

#include <ostream>

namespace finwing {
namespace {

std::vector<std::string> InputKeys(size_t m) {
  std::vector<std::string> keys = gait::InputWaveformKeys(m);
  keys.push_back(VibrationPlugin::kOmega);
  return keys;
}

}  // namespace

std::vector<std::string> VibrationPlugin::Keys() {
  std::vector<std::string> keys = {kKp, kKd, kTarget, kBias};
  for (const auto& k : InputKeys(kMaxJoints)) keys.push_back(k);
  return keys;
}

void VibrationPlugin::Init(const mjModel* m, Config& config,
                           const PluginSet& /*plugins*/) {
  joints_ =
      ResolveActuatedJoints(m, instance_id(), config, "vibration controller");
  const size_t n = joints_.size();
  if (n > kMaxJoints) {
    throw ConfigError(config.where() + ": drives " + std::to_string(n) +
                      " joints; at most " + std::to_string(kMaxJoints));
  }
  kp_ = config.NumberList(kKp, std::vector<double>(n, 0.0), n,
                          Range::NonNegative(), "N/m or N m/rad");
  kd_ = config.NumberList(kKd, std::vector<double>(n, 0.0), n,
                          Range::NonNegative(), "N s/m or N m s/rad");
  target_ = config.NumberList(kTarget, std::vector<double>(n, 0.0), n,
                              Range::Any(), "m or rad");
  bias_ = config.NumberList(kBias, std::vector<double>(n, 0.0), n, Range::Any(),
                            "N or N m");
  input_keys_ = config.Values(InputKeys(n));
  omega_ = config.RequiredNumber(kOmega, Range::Positive(), "1/s");
  inputs_ = gait::ParseInputWaveforms(config, n);
  std::vector<std::string> known = {kKp, kKd, kTarget, kBias};
  for (const auto& k : InputKeys(n)) known.push_back(k);
  config.Finish(known);
  Rebuild();
}

void VibrationPlugin::SetInputs(
    const std::map<std::string, std::string>& overrides,
    const std::string& where) {
  std::map<std::string, std::string> merged = input_keys_;
  // A new shape replaces the old shape's keys rather than mixing with them.
  if (overrides.count(gait::kInputShape)) {
    std::map<std::string, std::string> kept;
    if (merged.count(kOmega)) kept[kOmega] = merged[kOmega];
    merged = kept;
  }
  for (const auto& [k, v] : overrides) merged[k] = v;
  Config config(where, merged);
  const double new_omega =
      config.RequiredNumber(kOmega, Range::Positive(), "1/s");
  gait::InputWaveforms new_inputs =
      gait::ParseInputWaveforms(config, joints_.size());
  config.Finish(InputKeys(joints_.size()));
  omega_ = new_omega;
  inputs_ = std::move(new_inputs);
  input_keys_ = std::move(merged);
  Rebuild();
}

void VibrationPlugin::Rebuild() {
  waveforms_ = inputs_.Make();
  forces_.assign(joints_.size(), 0.0);
}

std::vector<double> VibrationPlugin::Breakpoints() const {
  std::vector<double> out;
  for (const auto& w : waveforms_) {
    for (double b : w->Breakpoints()) out.push_back(b / omega_);
  }
  return out;
}

std::vector<double> VibrationPlugin::VibrationalForces(double t) const {
  std::vector<double> u(joints_.size(), 0.0);
  for (size_t k = 0; k < joints_.size(); ++k) {
    u[k] = omega_ * waveforms_[k]->At(omega_ * t).accel;
  }
  return u;
}

void VibrationPlugin::Compute(const mjModel* /*m*/, mjData* d, Capability) {
  const std::vector<double> v = vibration_on_
                                    ? VibrationalForces(d->time)
                                    : std::vector<double>(joints_.size(), 0.0);
  for (size_t k = 0; k < joints_.size(); ++k) {
    const ActuatedJoint& j = joints_[k];
    forces_[k] = bias_[k] - kp_[k] * (d->qpos[j.qpos] - target_[k]) -
                 kd_[k] * d->qvel[j.dof] + v[k];
    d->actuator_force[j.actuator] = forces_[k] / j.gear;
  }
}

void VibrationPlugin::CopySettingsFrom(const Plugin& other) {
  const auto& o = static_cast<const VibrationPlugin&>(other);
  omega_ = o.omega_;
  inputs_ = o.inputs_;
  input_keys_ = o.input_keys_;
  vibration_on_ = o.vibration_on_;
  Rebuild();
}

void VibrationPlugin::Describe(std::ostream& os) const {
  auto list = [&os](const char* label, const std::vector<double>& v) {
    os << "  " << label;
    for (size_t k = 0; k < v.size(); ++k) os << (k ? "," : "") << v[k];
    os << "\n";
  };
  os << "  joints = ";
  for (size_t k = 0; k < joints_.size(); ++k) {
    os << (k ? "," : "") << joints_[k].name;
  }
  os << "\n";
  list("kp     = ", kp_);
  list("kd     = ", kd_);
  list("target = ", target_);
  list("bias   = ", bias_);
  os << "  omega  = " << omega_ << " 1/s (period " << inputs_.period / omega_
     << " s)\n  inputs = " << inputs_.ToString() << "\n";
}

}  // namespace finwing
