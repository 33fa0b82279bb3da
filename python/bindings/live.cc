// The gait servo of a model the user steps with mujoco.mj_step: the Python
// layer passes the addresses of a mujoco.MjModel and its mujoco.MjData
// (their `_address`), whose plugin instances finwing's library made.
#include <mujoco/mujoco.h>
#include <nanobind/nanobind.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/string.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "plugins/config/config.h"
#include "plugins/gait_servo/gait_servo_plugin.h"
#include "plugins/host/plugin_set.h"
#include "python/bindings/bindings.h"

namespace nb = nanobind;

namespace finwing::python {
namespace {

struct Live {
  const mjModel* m;
  mjData* d;
};

Live FromAddresses(std::uintptr_t model, std::uintptr_t data) {
  // NOLINTBEGIN(performance-no-int-to-ptr): MjModel._address, MjData._address
  return {reinterpret_cast<const mjModel*>(model),
          reinterpret_cast<mjData*>(data)};
  // NOLINTEND(performance-no-int-to-ptr)
}

// The servo named `instance`, or the model's only one when it is empty.
GaitServoPlugin& Servo(const Live& live, const std::string& instance) {
  PluginSet* set = PluginSet::Of(live.m, live.d);
  const std::vector<GaitServoPlugin*> servos =
      set ? set->All<GaitServoPlugin>() : std::vector<GaitServoPlugin*>{};
  if (instance.empty()) {
    if (servos.size() != 1) {
      throw ConfigError("the model has " + std::to_string(servos.size()) +
                        " finwing.gait_servo instances; name one");
    }
    return *servos.front();
  }
  auto* servo = set ? set->Find<GaitServoPlugin>(instance) : nullptr;
  if (servo == nullptr) {
    throw ConfigError("the model has no finwing.gait_servo instance '" +
                      instance + "'");
  }
  return *servo;
}

void SetGait(std::uintptr_t model, std::uintptr_t data,
             const std::map<std::string, std::string>& overrides,
             const std::string& instance) {
  Servo(FromAddresses(model, data), instance).SetGait(overrides, "gait");
}

std::string Gait(std::uintptr_t model, std::uintptr_t data,
                 const std::string& instance) {
  const GaitServoPlugin& servo = Servo(FromAddresses(model, data), instance);
  return servo.gait().ToString(servo.layout());
}

void StartOnPath(std::uintptr_t model, std::uintptr_t data,
                 const std::string& instance) {
  const Live live = FromAddresses(model, data);
  Servo(live, instance).SetStateOnPath(live.m, live.d);
}

}  // namespace

void BindLive(nb::module_& m) {
  m.def("servo_set_gait", &SetGait, nb::arg("model"), nb::arg("data"),
        nb::arg("overrides"), nb::arg("instance"),
        "Merges gait keys over the servo's model gait (strict parse).");
  m.def("servo_gait", &Gait, nb::arg("model"), nb::arg("data"),
        nb::arg("instance"), "The servo's gait as key=value text.");
  m.def("servo_start_on_path", &StartOnPath, nb::arg("model"), nb::arg("data"),
        nb::arg("instance"),
        "Puts the servo's joints on their paths at data.time.");
}

}  // namespace finwing::python
