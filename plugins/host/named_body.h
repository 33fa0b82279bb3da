// The body a plugin instance names in its configuration.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "plugins/config/config.h"

namespace finwing {

// The id of the body named by the required key `key`, its name in `*name`.
// Throws ConfigError naming the key when the model has no such body, or
// when the body is the world or welded to it: no force there does anything.
int RequiredMovingBody(const mjModel* m, Config& config, const std::string& key,
                       std::string* name);

}  // namespace finwing
