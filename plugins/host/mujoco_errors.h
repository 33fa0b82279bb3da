// MuJoCo's errors as C++ exceptions in finwing's own programs.
#pragma once

#include <stdexcept>

namespace finwing {

class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Routes mju_error to a MujocoError and writes mju_warning text to stderr
// instead of MUJOCO_LOG.TXT, unless the program installed handlers of its
// own. Idempotent. finwing::Simulation calls it; the plugins never do, so a
// host program (Python, a viewer) keeps its own handlers.
void InstallMujocoHandlers();

}  // namespace finwing
