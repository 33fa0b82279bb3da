// finwing's plugin classes as MuJoCo engine plugins: each class registers
// itself with mjp_registerPlugin from its folder (register.cc, run when the
// plugin library loads), under the name "finwing.CLASS", with its
// configuration keys and what it computes.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "plugins/host/plugin.h"

namespace finwing {

using PluginFactory = std::function<std::unique_ptr<Plugin>()>;

struct PluginClass {
  std::string name;               // "finwing.foil"
  std::vector<std::string> keys;  // every configuration key it accepts
  unsigned capabilities = 0;      // Capability bits
  PluginFactory factory;
  int sensor_dim = 0;  // kSensor: the values of each of its plugin sensors
  // The values of each instance in mjData.plugin_state (Plugin::state()).
  int state_size = 0;
  int slot = -1;  // MuJoCo's registry slot
};

// Registers a class with MuJoCo and with finwing. Throws std::logic_error
// when MuJoCo refuses it (a name taken by another plugin).
void RegisterPluginClass(PluginClass plugin_class);

// T::kStateSize, when T declares one, is its state_size.
template <class T>
void RegisterPluginClass(const std::string& name, int sensor_dim = 0) {
  int state_size = 0;
  if constexpr (requires { T::kStateSize; }) state_size = T::kStateSize;
  RegisterPluginClass(PluginClass{name, T::Keys(), T::kCapabilities,
                                  [] { return std::make_unique<T>(); },
                                  sensor_dim, state_size});
}

// The finwing class registered at MuJoCo's slot `slot`; nullptr for other
// plugins.
const PluginClass* FindPluginClass(int slot);
// The finwing class named `name`; nullptr when there is none.
const PluginClass* FindPluginClass(const std::string& name);
// "finwing.added_mass, finwing.balance, ...".
std::string PluginClassNames();

// The absolute path of the shared library that holds finwing's plugins, for
// other MuJoCo programs to load (mj_loadPluginLibrary).
std::string PluginLibraryPath();

}  // namespace finwing
