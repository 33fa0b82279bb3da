#include "plugins/gait_servo/gait_servo_plugin.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "plugins/config/number_text.h"
#include "plugins/host/actuated_joints.h"
#include "plugins/host/plugin_set.h"

namespace finwing {
namespace {

// Every gait set at run time in this process, by its number: a 52-bit hash
// of its keys (an integer a double holds exactly, never 0, the model's
// gait), so that a number in plugin_state names the same gait in every
// mjData and in every process that has set that gait.
class GaitBook {
 public:
  static GaitBook& Get() {
    static auto* book = new GaitBook();
    return *book;
  }
  double Number(const std::map<std::string, std::string>& keys) {
    uint64_t hash = 14695981039346656037ull;  // FNV-1a
    for (const auto& [k, v] : keys) {
      for (const std::string& text :
           {k, std::string("="), v, std::string(";")}) {
        for (const char c : text) {
          hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
        }
      }
    }
    const double number = static_cast<double>((hash >> 12) | 1);
    std::lock_guard lock(mutex_);
    const auto [it, added] = gaits_.emplace(number, keys);
    if (!added && it->second != keys) {
      throw std::logic_error("two gaits share the number " +
                             FormatNumber(number));
    }
    return number;
  }
  // The keys of gait `number`; false when no gait of the process has it.
  bool Keys(double number, std::map<std::string, std::string>* keys) {
    std::lock_guard lock(mutex_);
    const auto it = gaits_.find(number);
    if (it == gaits_.end()) return false;
    *keys = it->second;
    return true;
  }

 private:
  std::mutex mutex_;
  std::map<double, std::map<std::string, std::string>> gaits_;
};

}  // namespace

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
  ParsedGait& model_gait = parsed_[0];
  model_gait.keys = config.Values(gait::GaitKeys());
  model_gait.gait = gait::ParseGait(config, layout_);
  model_gait.waveforms = model_gait.gait.Waveforms();
  config.Finish(Keys());
  torques_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints_.size()));
}

void GaitServoPlugin::Reset() {
  number_ = 0;
  if (mjtNum* s = state()) s[0] = 0;
}

const GaitServoPlugin::ParsedGait& GaitServoPlugin::Parsed(
    double number) const {
  auto it = parsed_.find(number);
  if (it != parsed_.end()) return it->second;
  std::map<std::string, std::string> keys;
  if (!GaitBook::Get().Keys(number, &keys)) {
    const bool whole =
        std::fabs(number) < 0x1p53 && number == std::trunc(number);
    throw ConfigError(where_ + ": plugin_state holds gait number " +
                      (whole ? std::to_string(static_cast<int64_t>(number))
                             : FormatNumber(number)) +
                      ", which no gait of this process has (0 is the "
                      "model's gait; set a gait in this process before a "
                      "state that names it)");
  }
  Config config(where_ + ": gait number " + FormatNumber(number), keys);
  ParsedGait g{gait::ParseGait(config, layout_), keys, {}};
  config.Finish(gait::GaitKeys());
  g.waveforms = g.gait.Waveforms();
  return parsed_.emplace(number, std::move(g)).first->second;
}

const GaitServoPlugin::ParsedGait& GaitServoPlugin::Live() const {
  const mjtNum* s = state();
  const double number = s ? s[0] : number_;
  if (number != live_number_) {
    live_ = &Parsed(number);
    live_number_ = number;
    paths_time_ = std::numeric_limits<double>::quiet_NaN();  // paths_ stale
  }
  return *live_;
}

void GaitServoPlugin::SetGait(
    const std::map<std::string, std::string>& overrides,
    const std::string& where) {
  Activate(gait::MergeGaitKeys(Live().keys, overrides), where);
}

void GaitServoPlugin::ReplaceGait(
    const std::map<std::string, std::string>& keys, const std::string& where) {
  Activate(keys, where);
}

void GaitServoPlugin::Activate(const std::map<std::string, std::string>& keys,
                               const std::string& where) {
  Config config(where, keys);
  gait::Gait g = gait::ParseGait(config, layout_);
  config.Finish(gait::GaitKeys());
  const double number =
      keys == parsed_.at(0).keys ? 0 : GaitBook::Get().Number(keys);
  if (!parsed_.count(number)) {
    auto waveforms = g.Waveforms();
    parsed_.emplace(number,
                    ParsedGait{std::move(g), keys, std::move(waveforms)});
  }
  number_ = number;
  if (mjtNum* s = state()) s[0] = number;
}

std::vector<gait::PathSample> GaitServoPlugin::CoordinatePaths(double t) const {
  const auto& waveforms = Live().waveforms;
  std::vector<gait::PathSample> out;
  out.reserve(waveforms.size());
  for (const auto& w : waveforms) out.push_back(w->At(t));
  return out;
}

std::vector<gait::PathSample> GaitServoPlugin::JointPaths(double t) const {
  std::vector<gait::PathSample> p;
  FillJointPaths(t, &p);
  return p;
}

void GaitServoPlugin::FillJointPaths(double t,
                                     std::vector<gait::PathSample>* p) const {
  const auto& waveforms = Live().waveforms;
  p->resize(waveforms.size());
  for (size_t k = 0; k < waveforms.size(); ++k) (*p)[k] = waveforms[k]->At(t);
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
  // RK4's two middle stages share a time; the paths are a function of it
  // (and of the live gait: Live marks them stale when it changes).
  try {
    Live();
  } catch (const ConfigError& e) {
    mju_error("%s", e.what());
  }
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
     << "  gait            = " << gait().ToString(layout_) << "\n"
     << "  period          = " << gait().period() << " s\n";
}

}  // namespace finwing
