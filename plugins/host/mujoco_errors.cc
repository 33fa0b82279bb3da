#include "plugins/host/mujoco_errors.h"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <mutex>

namespace finwing {
namespace {

void ErrorHandler(const char* msg) { throw MujocoError(msg); }

void WarningHandler(const char* msg) {
  std::fprintf(stderr, "finwing: MuJoCo warning: %s\n", msg);
}

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!mju_user_error) mju_user_error = &ErrorHandler;
    if (!mju_user_warning) mju_user_warning = &WarningHandler;
  });
}

}  // namespace finwing
