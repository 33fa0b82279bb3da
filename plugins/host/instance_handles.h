// Where finwing finds the plugin instances of an mjData: by the mjData's
// address, never through mjData.plugin_data. MuJoCo's Python bindings
// unpickle an MjData by making a new one (whose instances init registers
// here) and then copying the pickled one's plugin_data over it, so that
// plugin_data names another mjData's instances, or, from another process,
// nothing at all. Looked up here, each mjData keeps its own instances, and
// each is destroyed once.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

namespace finwing {

class Plugin;
class PluginSet;

struct InstanceHandle {
  std::shared_ptr<PluginSet> set;
  Plugin* plugin = nullptr;  // nullptr for an instance of another library
};

// Registers the handle of instance `instance` of d (mjpPlugin.init).
void AddInstanceHandle(const mjModel* m, const mjData* d, int instance,
                       std::unique_ptr<InstanceHandle> handle);
// Destroys it (mjpPlugin.destroy); nothing when there is none.
void RemoveInstanceHandle(const mjData* d, int instance);
// The handle of instance `instance` of d; nullptr when there is none. Cheap
// while one thread keeps stepping the same mjData.
const InstanceHandle* FindInstanceHandle(const mjData* d, int instance);
// The handle of instance `instance` of the mjData whose plugin_state holds
// `state` (mjpPlugin.reset, which gets no mjData); nullptr when none does.
const InstanceHandle* FindInstanceHandleByState(const mjtNum* state,
                                                int instance);

}  // namespace finwing
