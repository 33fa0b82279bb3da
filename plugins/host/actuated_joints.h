// Joints driven by a finwing actuator plugin (the gait servo, the vibration
// controller): each is an <actuator><plugin joint="J" instance="I"/> of the
// instance, in the order of <actuator>. The plugin writes actuator_force, so
// MuJoCo's actuator forces and sensors see its forces.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "plugins/config/config.h"

namespace finwing {

struct ActuatedJoint {
  std::string name;
  int joint = -1;
  int dof = -1;
  int qpos = -1;
  int actuator = -1;
  double gear = 1;  // generalised force per unit actuator force
  bool hinge = false;
};

// The joints of the plugin actuators of `instance`. Throws ConfigError with
// `config`'s location: no actuator, an actuator that is not on a hinge or a
// slide, a joint driven twice, a force-limited actuator (`user` needs
// unlimited force).
std::vector<ActuatedJoint> ResolveActuatedJoints(const mjModel* m, int instance,
                                                 const Config& config,
                                                 const std::string& user);

}  // namespace finwing
