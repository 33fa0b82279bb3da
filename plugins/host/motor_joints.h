// Joints driven through motor actuators: the plugins that set joint forces
// (the gait servo, the vibration controller) write ctrl of an unlimited
// motor on each joint, so MuJoCo's actuator forces and sensors see them.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "plugins/host/config.h"

namespace finwing {

struct MotorJoint {
  std::string name;
  int joint = -1;
  int dof = -1;
  int qpos = -1;
  int actuator = -1;
  double gear = 1;  // generalised force per unit ctrl
  bool hinge = false;
};

// Resolves the hinge or slide joints named in `key` of `config`, each with
// an unlimited motor (fixed gain, no bias, no dynamics). Throws ConfigError
// naming the key and the joint: unknown joint, wrong type, listed twice, no
// motor, ctrllimited motor.
std::vector<MotorJoint> ResolveMotorJoints(const mjModel* m, Config& config,
                                           const std::string& key,
                                           const std::string& user);

}  // namespace finwing
