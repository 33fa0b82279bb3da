#include "plugins/host/motor_joints.h"

#include <algorithm>

namespace finwing {

std::vector<MotorJoint> ResolveMotorJoints(const mjModel* m, Config& config,
                                           const std::string& key,
                                           const std::string& user) {
  std::vector<MotorJoint> out;
  for (const auto& name : config.RequiredList(key)) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0) {
      throw ConfigError(
          config.KeyMessage(key, "no <joint name=\"" + name + "\">"));
    }
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) {
      throw ConfigError(config.KeyMessage(
          key, "joint '" + name + "' is not a hinge or a slide"));
    }
    if (std::any_of(out.begin(), out.end(),
                    [j](const MotorJoint& mj) { return mj.joint == j; })) {
      throw ConfigError(
          config.KeyMessage(key, "joint '" + name + "' is listed twice"));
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
          config.KeyMessage(key, "joint '" + name +
                                     "' has no motor actuator; add <motor "
                                     "joint=\"" +
                                     name + "\"/> to <actuator>"));
    }
    if (m->actuator_ctrllimited[actuator]) {
      throw ConfigError(config.KeyMessage(
          key, "the motor on joint '" + name + "' is ctrllimited; the " + user +
                   " needs unlimited torque"));
    }
    MotorJoint mj;
    mj.name = name;
    mj.joint = j;
    mj.dof = m->jnt_dofadr[j];
    mj.qpos = m->jnt_qposadr[j];
    mj.actuator = actuator;
    mj.gear = m->actuator_gear[6 * actuator] *
              m->actuator_gainprm[mjNGAIN * actuator];
    mj.hinge = m->jnt_type[j] == mjJNT_HINGE;
    out.push_back(mj);
  }
  return out;
}

}  // namespace finwing
