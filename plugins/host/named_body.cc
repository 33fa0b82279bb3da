#include "plugins/host/named_body.h"

namespace finwing {

int RequiredMovingBody(const mjModel* m, Config& config, const std::string& key,
                       std::string* name) {
  *name = config.RequiredString(key);
  const int body = mj_name2id(m, mjOBJ_BODY, name->c_str());
  if (body <= 0) {
    throw ConfigError(
        config.KeyMessage(key, "no moving <body name=\"" + *name + "\">"));
  }
  if (m->body_weldid[body] == 0) {
    throw ConfigError(config.KeyMessage(
        key, "body '" + *name +
                 "' does not move (no joint between it and the world)"));
  }
  return body;
}

}  // namespace finwing
