#include "plugins/gait/gait_servo_plugin.h"

#include <algorithm>
#include <cmath>

#include "plugins/host/plugin_set.h"

namespace finwing {

void GaitServoPlugin::Init(const mjModel* m, Config& config,
                           const PluginSet& /*plugins*/) {
  where_ = config.where();
  joint_names_ = config.RequiredList(kJoints);
  const std::string mapping =
      config.Choice(kMapping, "joint", {"joint", "body_relative"});
  body_relative_ = mapping == "body_relative";
  correction_rate_ = config.Number(kCorrectionRate, 0.02 / m->opt.timestep,
                                   Range::Positive(), "1/s");
  for (const auto& name : joint_names_) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0) {
      throw ConfigError(
          config.KeyMessage(kJoints, "no <joint name=\"" + name + "\">"));
    }
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) {
      throw ConfigError(config.KeyMessage(
          kJoints, "joint '" + name + "' is not a hinge or a slide"));
    }
    if (std::find(joints_.begin(), joints_.end(), j) != joints_.end()) {
      throw ConfigError(
          config.KeyMessage(kJoints, "joint '" + name + "' is listed twice"));
    }
    int actuator = -1;
    for (int a = 0; a < m->nu; ++a) {
      if (m->actuator_trntype[a] == mjTRN_JOINT &&
          m->actuator_trnid[2 * a] == j &&
          m->actuator_gaintype[a] == mjGAIN_FIXED &&
          m->actuator_biastype[a] == mjBIAS_NONE &&
          m->actuator_dyntype[a] == mjDYN_NONE) {
        actuator = a;
      }
    }
    if (actuator < 0) {
      throw ConfigError(
          config.KeyMessage(kJoints, "joint '" + name +
                                         "' has no motor actuator; add <motor "
                                         "joint=\"" +
                                         name + "\"/> to <actuator>"));
    }
    if (m->actuator_ctrllimited[actuator]) {
      throw ConfigError(config.KeyMessage(
          kJoints, "the motor on joint '" + name +
                       "' is ctrllimited; the servo needs unlimited torque"));
    }
    joints_.push_back(j);
    dofs_.push_back(m->jnt_dofadr[j]);
    actuators_.push_back(actuator);
    gear_.push_back(m->actuator_gear[6 * actuator] *
                    m->actuator_gainprm[mjNGAIN * actuator]);
    layout_.angular.push_back(m->jnt_type[j] == mjJNT_HINGE);
  }
  others_act_ = m->nu > static_cast<int>(actuators_.size());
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
              kJoints, "body_relative needs a chain: joint '" +
                           joint_names_[k] + "' is not on a child of '" +
                           joint_names_[k - 1] + "'s body"));
        }
      }
    }
    layout_.pairs = joints_.size() % 2 == 0;
  }
  gait_keys_ = config.Values(gait::GaitKeys());
  gait_ = gait::ParseGait(config, layout_);
  waveforms_ = gait_.Waveforms();
  std::vector<std::string> known = {kJoints, kMapping, kCorrectionRate};
  for (const auto& k : gait::GaitKeys()) known.push_back(k);
  config.Finish(known);
  const size_t n = joints_.size();
  f_.resize(m->nv);
  x_.resize(m->nv);
  unit_.assign(m->nv, 0.0);
  minv_col_.resize(m->nv);
  minv_pp_.resize(n, n);
  rhs_.resize(n);
  torques_ = Eigen::VectorXd::Zero(n);
}

void GaitServoPlugin::SetGait(
    const std::map<std::string, std::string>& overrides,
    const std::string& where) {
  std::map<std::string, std::string> merged = gait_keys_;
  for (const auto& [k, v] : overrides) merged[k] = v;
  Config config(where, merged);
  gait::Gait g = gait::ParseGait(config, layout_);
  config.Finish(gait::GaitKeys());
  gait_ = std::move(g);
  gait_keys_ = std::move(merged);
  waveforms_ = gait_.Waveforms();
}

std::vector<gait::PathSample> GaitServoPlugin::CoordinatePaths(double t) const {
  std::vector<gait::PathSample> out;
  out.reserve(waveforms_.size());
  for (const auto& w : waveforms_) out.push_back(w->At(t));
  return out;
}

std::vector<gait::PathSample> GaitServoPlugin::JointPaths(double t) const {
  std::vector<gait::PathSample> p = CoordinatePaths(t);
  if (!body_relative_) return p;
  // Joint k of the chain: phi_k - phi_(k-1), linear, so rates and
  // accelerations map the same way.
  for (size_t k = p.size(); k-- > 1;) {
    p[k].value -= p[k - 1].value;
    p[k].rate -= p[k - 1].rate;
    p[k].accel -= p[k - 1].accel;
  }
  return p;
}

void GaitServoPlugin::SetStateOnPath(const mjModel* m, mjData* d) const {
  const auto paths = JointPaths(d->time);
  for (size_t k = 0; k < joints_.size(); ++k) {
    d->qpos[m->jnt_qposadr[joints_[k]]] = paths[k].value;
    d->qvel[dofs_[k]] = paths[k].rate;
  }
}

void GaitServoPlugin::Compute(const mjModel* m, mjData* d, Capability) {
  const int nv = m->nv;
  const size_t n = joints_.size();
  for (size_t k = 0; k < n; ++k) d->ctrl[actuators_[k]] = 0;
  // f: every generalised force but the servo's (passive, bias, applied,
  // other actuators).
  for (int i = 0; i < nv; ++i) {
    f_[i] = d->qfrc_passive[i] - d->qfrc_bias[i] + d->qfrc_applied[i];
  }
  for (int b = 1; b < m->nbody; ++b) {
    const mjtNum* w = d->xfrc_applied + 6 * b;
    if (w[0] || w[1] || w[2] || w[3] || w[4] || w[5]) {
      mj_applyFT(m, d, w, w + 3, d->xipos + 3 * b, b, f_.data());
    }
  }
  if (others_act_) {
    mj_fwdActuation(m, d);
    for (int i = 0; i < nv; ++i) f_[i] += d->qfrc_actuator[i];
  }
  mj_solveM(m, d, x_.data(), f_.data(), 1);
  for (size_t c = 0; c < n; ++c) {
    unit_[dofs_[c]] = 1.0;
    mj_solveM(m, d, minv_col_.data(), unit_.data(), 1);
    unit_[dofs_[c]] = 0.0;
    for (size_t r = 0; r < n; ++r) minv_pp_(r, c) = minv_col_[dofs_[r]];
  }
  const auto paths = JointPaths(d->time);
  const double w = correction_rate_;
  for (size_t k = 0; k < n; ++k) {
    const double q = d->qpos[m->jnt_qposadr[joints_[k]]];
    const double v = d->qvel[dofs_[k]];
    const double a_cmd = paths[k].accel + w * w * (paths[k].value - q) +
                         2 * w * (paths[k].rate - v);
    rhs_[k] = a_cmd - x_[dofs_[k]];
  }
  torques_ = minv_pp_.ldlt().solve(rhs_);
  for (size_t k = 0; k < n; ++k)
    d->ctrl[actuators_[k]] = torques_[k] / gear_[k];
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
