#include "plugins/gait_servo/gait_servo_plugin.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plugins/host/actuated_joints.h"
#include "plugins/host/plugin_set.h"

namespace finwing {

std::vector<std::string> GaitServoPlugin::Keys() {
  std::vector<std::string> keys = {kMapping, kCorrectionRate};
  for (const auto& k : gait::GaitKeys()) keys.push_back(k);
  return keys;
}

void GaitServoPlugin::Init(const mjModel* m, Config& config,
                           const PluginSet& plugins) {
  where_ = config.where();
  plugins_ = &plugins;
  const auto joints = ResolveActuatedJoints(m, instance_id(), config, "servo");
  for (const auto& aj : joints) {
    joint_names_.push_back(aj.name);
    joints_.push_back(aj.joint);
    dofs_.push_back(aj.dof);
    actuators_.push_back(aj.actuator);
    gear_.push_back(aj.gear);
    layout_.angular.push_back(aj.hinge);
  }
  const std::string mapping =
      config.Choice(kMapping, "joint", {"joint", "body_relative"});
  body_relative_ = mapping == "body_relative";
  correction_rate_ = config.Number(kCorrectionRate, 0.02 / m->opt.timestep,
                                   Range::Positive(), "1/s");
  if (body_relative_) {
    for (size_t k = 0; k < joints_.size(); ++k) {
      if (!layout_.angular[k]) {
        throw ConfigError(
            config.KeyMessage(kMapping, "body_relative needs hinges; '" +
                                            joint_names_[k] + "' is a slide"));
      }
      if (k > 0) {
        const int body = m->jnt_bodyid[joints_[k]];
        const int prev = m->jnt_bodyid[joints_[k - 1]];
        if (m->body_parentid[body] != prev) {
          throw ConfigError(config.KeyMessage(
              kMapping, "body_relative needs a chain: joint '" +
                            joint_names_[k] + "' is not on a child of '" +
                            joint_names_[k - 1] + "'s body"));
        }
      }
    }
    layout_.pairs = joints_.size() % 2 == 0;
  }
  gait_keys_ = config.Values(gait::GaitKeys());
  gait_ = gait::ParseGait(config, layout_);
  SetWaveforms();
  config.Finish(Keys());
  torques_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints_.size()));
}

void GaitServoPlugin::CopySettingsFrom(const Plugin& other) {
  const auto& o = static_cast<const GaitServoPlugin&>(other);
  gait_ = o.gait_;
  gait_keys_ = o.gait_keys_;
  SetWaveforms();
  correction_rate_ = o.correction_rate_;
}

void GaitServoPlugin::SetGait(
    const std::map<std::string, std::string>& overrides,
    const std::string& where) {
  std::map<std::string, std::string> merged =
      gait::MergeGaitKeys(gait_keys_, overrides);
  Config config(where, merged);
  gait::Gait g = gait::ParseGait(config, layout_);
  config.Finish(gait::GaitKeys());
  gait_ = std::move(g);
  gait_keys_ = std::move(merged);
  SetWaveforms();
}

void GaitServoPlugin::SetWaveforms() {
  waveforms_ = gait_.Waveforms();
  paths_time_ = std::numeric_limits<double>::quiet_NaN();  // paths_ stale
}

std::vector<gait::PathSample> GaitServoPlugin::CoordinatePaths(double t) const {
  std::vector<gait::PathSample> out;
  out.reserve(waveforms_.size());
  for (const auto& w : waveforms_) out.push_back(w->At(t));
  return out;
}

std::vector<gait::PathSample> GaitServoPlugin::JointPaths(double t) const {
  std::vector<gait::PathSample> p;
  FillJointPaths(t, &p);
  return p;
}

void GaitServoPlugin::FillJointPaths(double t,
                                     std::vector<gait::PathSample>* p) const {
  p->resize(waveforms_.size());
  for (size_t k = 0; k < waveforms_.size(); ++k) (*p)[k] = waveforms_[k]->At(t);
  if (!body_relative_) return;
  // Joint k of the chain: phi_k - phi_(k-1), linear, so rates and
  // accelerations map the same way.
  for (size_t k = p->size(); k-- > 1;) {
    (*p)[k].value -= (*p)[k - 1].value;
    (*p)[k].rate -= (*p)[k - 1].rate;
    (*p)[k].accel -= (*p)[k - 1].accel;
  }
}

void GaitServoPlugin::SetStateOnPath(const mjModel* m, mjData* d) const {
  const auto paths = JointPaths(d->time);
  for (size_t k = 0; k < joints_.size(); ++k) {
    d->qpos[m->jnt_qposadr[joints_[k]]] = paths[k].value;
    d->qvel[dofs_[k]] = paths[k].rate;
  }
}

void GaitServoPlugin::CommandedAccelerations(const mjModel* m, const mjData* d,
                                             Eigen::VectorXd* a_cmd) const {
  // RK4's two middle stages share a time; the paths are a function of it.
  if (!(d->time == paths_time_)) {
    FillJointPaths(d->time, &paths_);
    paths_time_ = d->time;
  }
  const auto& paths = paths_;
  const double w = correction_rate_;
  a_cmd->resize(static_cast<Eigen::Index>(joints_.size()));
  for (size_t k = 0; k < joints_.size(); ++k) {
    const double q = d->qpos[m->jnt_qposadr[joints_[k]]];
    const double v = d->qvel[dofs_[k]];
    (*a_cmd)[static_cast<Eigen::Index>(k)] = paths[k].accel +
                                             w * w * (paths[k].value - q) +
                                             2 * w * (paths[k].rate - v);
  }
}

void GaitServoPlugin::Compute(const mjModel* /*m*/, mjData* d, Capability) {
  const bool silent = plugins_->measuring_other_actuators();
  for (size_t k = 0; k < actuators_.size(); ++k) {
    d->actuator_force[actuators_[k]] =
        silent ? 0.0 : torques_[static_cast<Eigen::Index>(k)] / gear_[k];
  }
}

void GaitServoPlugin::Describe(std::ostream& os) const {
  os << "  joints          = ";
  for (size_t k = 0; k < joint_names_.size(); ++k) {
    os << (k ? "," : "") << joint_names_[k];
  }
  os << "\n  mapping         = "
     << (body_relative_ ? "body_relative (3.2)" : "joint") << "\n"
     << "  correction_rate = " << correction_rate_ << " 1/s\n"
     << "  gait            = " << gait_.ToString(layout_) << "\n"
     << "  period          = " << gait_.period() << " s\n";
}

}  // namespace finwing
