#include "plugins/host/registry.h"

#include <dlfcn.h>
#include <mujoco/mjplugin.h>

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "plugins/host/plugin_set.h"

namespace finwing {
namespace {

struct Classes {
  std::mutex mutex;
  // Never shrinks: MuJoCo keeps pointers to the names and keys.
  std::vector<std::unique_ptr<PluginClass>> entries;
  std::vector<std::vector<const char*>> key_pointers;
};

Classes& AllClasses() {
  static auto* classes = new Classes();
  return *classes;
}

int Init(const mjModel* m, mjData* d, int instance) {
  return PluginSet::InitInstance(m, d, instance);
}
void Destroy(mjData* d, int instance) {
  PluginSet::DestroyInstance(d, instance);
}
void Copy(mjData* dest, const mjModel* m, const mjData* src, int instance) {
  PluginSet::CopyInstance(dest, m, src, instance);
}
void Reset(const mjModel* /*m*/, mjtNum* state, void* /*data*/, int instance) {
  PluginSet::ResetInstance(state, instance);
}
void Compute(const mjModel* m, mjData* d, int instance, int capability) {
  PluginSet::ComputeInstance(m, d, instance, capability);
}
int StateSize(const mjModel* m, int instance) {
  const PluginClass* cls = FindPluginClass(m->plugin[instance]);
  return cls ? cls->state_size : 0;
}
int SensorDim(const mjModel* m, int instance, int /*sensor_id*/) {
  const PluginClass* cls = FindPluginClass(m->plugin[instance]);
  return cls ? cls->sensor_dim : 0;
}

}  // namespace

void RegisterPluginClass(PluginClass plugin_class) {
  Classes& classes = AllClasses();
  std::lock_guard lock(classes.mutex);
  auto entry = std::make_unique<PluginClass>(std::move(plugin_class));
  std::vector<const char*> keys;
  for (const auto& k : entry->keys) keys.push_back(k.c_str());
  classes.key_pointers.push_back(std::move(keys));

  mjpPlugin p;
  mjp_defaultPlugin(&p);
  p.name = entry->name.c_str();
  p.nattribute = static_cast<int>(classes.key_pointers.back().size());
  p.attributes = classes.key_pointers.back().data();
  // Every finwing plugin takes part in the passive evaluation: the last
  // instance of a model evaluates them all (PluginSet::ComputePassive).
  p.capabilityflags = mjPLUGIN_PASSIVE;
  if (entry->capabilities & kActuator) p.capabilityflags |= mjPLUGIN_ACTUATOR;
  if (entry->capabilities & kSensor) {
    // After the acceleration stage: the added-mass force needs qacc.
    p.capabilityflags |= mjPLUGIN_SENSOR;
    p.needstage = mjSTAGE_ACC;
    p.nsensordata = &SensorDim;
  }
  p.nstate = &StateSize;
  p.init = &Init;
  p.destroy = &Destroy;
  p.copy = &Copy;
  p.reset = &Reset;
  p.compute = &Compute;
  entry->slot = mjp_registerPlugin(&p);
  if (entry->slot < 0) {
    throw std::logic_error("MuJoCo refused to register plugin " + entry->name);
  }
  classes.entries.push_back(std::move(entry));
}

const PluginClass* FindPluginClass(int slot) {
  Classes& classes = AllClasses();
  std::lock_guard lock(classes.mutex);
  for (const auto& e : classes.entries) {
    if (e->slot == slot) return e.get();
  }
  return nullptr;
}

const PluginClass* FindPluginClass(const std::string& name) {
  Classes& classes = AllClasses();
  std::lock_guard lock(classes.mutex);
  for (const auto& e : classes.entries) {
    if (e->name == name) return e.get();
  }
  return nullptr;
}

std::string PluginClassNames() {
  Classes& classes = AllClasses();
  std::lock_guard lock(classes.mutex);
  std::vector<std::string> names;
  for (const auto& e : classes.entries) names.push_back(e->name);
  std::sort(names.begin(), names.end());
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string PluginLibraryPath() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&PluginLibraryPath), &info) == 0 ||
      info.dli_fname == nullptr) {
    return "";
  }
  std::error_code ec;
  const auto path = std::filesystem::canonical(info.dli_fname, ec);
  return ec ? std::string(info.dli_fname) : path.string();
}

}  // namespace finwing
