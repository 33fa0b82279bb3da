#include "plugins/host/actuated_joints.h"

#include <algorithm>

namespace finwing {

std::vector<ActuatedJoint> ResolveActuatedJoints(const mjModel* m, int instance,
                                                 const Config& config,
                                                 const std::string& user) {
  std::vector<ActuatedJoint> out;
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_plugin[a] != instance) continue;
    const char* actuator_name = m->names + m->name_actuatoradr[a];
    const std::string label =
        "<actuator><plugin name=\"" + std::string(actuator_name) + "\">";
    if (m->actuator_trntype[a] != mjTRN_JOINT) {
      throw ConfigError(config.where() + ": " + label +
                        " must drive a joint (joint=\"...\")");
    }
    const int j = m->actuator_trnid[2 * a];
    const std::string name = m->names + m->name_jntadr[j];
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) {
      throw ConfigError(config.where() + ": " + label + ": joint '" + name +
                        "' is not a hinge or a slide");
    }
    if (std::any_of(out.begin(), out.end(),
                    [j](const ActuatedJoint& aj) { return aj.joint == j; })) {
      throw ConfigError(config.where() + ": joint '" + name +
                        "' is driven by two of its actuators");
    }
    if (m->actuator_forcelimited[a]) {
      throw ConfigError(config.where() + ": " + label +
                        " is forcelimited; the " + user +
                        " needs unlimited force");
    }
    ActuatedJoint aj;
    aj.name = name;
    aj.joint = j;
    aj.dof = m->jnt_dofadr[j];
    aj.qpos = m->jnt_qposadr[j];
    aj.actuator = a;
    aj.gear = m->actuator_gear[6 * a];
    aj.hinge = m->jnt_type[j] == mjJNT_HINGE;
    out.push_back(aj);
  }
  if (out.empty()) {
    throw ConfigError(config.where() +
                      ": no actuator uses this instance; add "
                      "<plugin joint=\"JOINT\" instance=\"" +
                      std::string(m->names + m->name_pluginadr[instance]) +
                      "\"/> to <actuator> for each joint the " + user +
                      " drives");
  }
  return out;
}

}  // namespace finwing
