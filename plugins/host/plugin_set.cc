#include "plugins/host/plugin_set.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <utility>

#include "plugins/host/accelerations.h"
#include "plugins/host/instance_handles.h"
#include "plugins/host/registry.h"
#include "plugins/host/stages.h"

namespace finwing {
namespace {

thread_local std::string tls_source;
thread_local std::string tls_last_init_error;

int FirstFinwingInstance(const mjModel* m) {
  for (int i = 0; i < m->nplugin; ++i) {
    if (FindPluginClass(m->plugin[i])) return i;
  }
  return -1;
}

std::string InstanceName(const mjModel* m, int instance) {
  return m->names + m->name_pluginadr[instance];
}

// The configuration of one instance: every declared key that has a value.
Config InstanceConfig(const mjModel* m, int instance, const PluginClass& cls,
                      const std::string& where) {
  std::map<std::string, std::string> values;
  for (const auto& key : cls.keys) {
    const char* v = mj_getPluginConfig(m, instance, key.c_str());
    if (v && v[0]) values[key] = v;
  }
  return Config(where, std::move(values));
}

// Refuses two instances of one class that take the same object (two added
// masses over one foil would count it twice).
void RefuseSharedObjects(const std::string& source,
                         const std::vector<std::unique_ptr<Plugin>>& plugins) {
  std::map<std::pair<std::string, std::string>, const Plugin*> owners;
  for (const auto& p : plugins) {
    const ExclusiveUses uses = p->Exclusive();
    for (const auto& object : uses.objects) {
      const auto [at, added] =
          owners.try_emplace({p->class_name(), object}, p.get());
      if (added) continue;
      throw ConfigError(source + ": " + p->class_name() + " instances '" +
                        at->second->instance_name() + "' and '" +
                        p->instance_name() + "' both " + uses.verb + " " +
                        object + ": " + uses.if_shared);
    }
  }
}

// Out of the hot path: the message is built only when it is needed.
[[gnu::cold, gnu::noinline]] void RefuseWithoutPassiveStage(
    const std::string& source) {
  mju_error("%s", NoPassiveStageMessage(source).c_str());
}

}  // namespace

ScopedModelSource::ScopedModelSource(const std::string& source)
    : previous_(tls_source) {
  tls_source = source;
}
ScopedModelSource::~ScopedModelSource() { tls_source = previous_; }

std::string TakeLastInitError() {
  std::string e;
  e.swap(tls_last_init_error);
  return e;
}

PluginSet::PluginSet() = default;
PluginSet::~PluginSet() = default;

int PluginSet::InitInstance(const mjModel* m, mjData* d, int instance) {
  try {
    const int first = FirstFinwingInstance(m);
    std::shared_ptr<PluginSet> set =
        instance == first ? Build(m) : FindInstanceHandle(d, first)->set;
    auto handle = std::make_unique<InstanceHandle>(InstanceHandle{set});
    for (const auto& p : set->instances_) {
      if (p->instance_id() != instance) continue;
      handle->plugin = p.get();
      if (m->plugin_statenum[instance] > 0) {
        p->BindState(d->plugin_state + m->plugin_stateadr[instance]);
      }
    }
    // Not read back (instance_handles.h); MuJoCo wants it non-zero.
    d->plugin_data[instance] = static_cast<uintptr_t>(instance) + 1;
    AddInstanceHandle(m, d, instance, std::move(handle));
    return 0;
  } catch (const std::exception& e) {
    tls_last_init_error = e.what();
    mju_warning("%s", e.what());
    return -1;
  }
}

void PluginSet::DestroyInstance(mjData* d, int instance) {
  RemoveInstanceHandle(d, instance);
  d->plugin_data[instance] = 0;
}

void PluginSet::CopyInstance(mjData* dest, const mjModel* /*m*/,
                             const mjData* src, int instance) {
  const InstanceHandle* from = FindInstanceHandle(src, instance);
  const InstanceHandle* to = FindInstanceHandle(dest, instance);
  if (from && to && from->plugin && to->plugin) {
    to->plugin->CopySettingsFrom(*from->plugin);
  }
}

void PluginSet::ResetInstance(const mjtNum* state, int instance) {
  const InstanceHandle* handle = FindInstanceHandleByState(state, instance);
  if (handle && handle->plugin) handle->plugin->Reset();
}

void PluginSet::ComputeInstance(const mjModel* m, mjData* d, int instance,
                                int capability) {
  // MuJoCo calls every instance; one does the work. The work is out of line,
  // so that the other calls cost a few instructions.
  const InstanceHandle* handle = FindInstanceHandle(d, instance);
  if (!handle) return;
  PluginSet& set = *handle->set;
  // MuJoCo asks for one capability per call.
  if (capability & mjPLUGIN_PASSIVE) {
    if (instance == set.last_instance_) set.ComputePassive(m, d);
  } else if (capability & mjPLUGIN_ACTUATOR && handle->plugin) {
    set.ComputeActuator(m, d, instance, *handle->plugin);
  } else if (capability & mjPLUGIN_SENSOR && handle->plugin) {
    handle->plugin->Compute(m, d, kSensor);
  }
}

void PluginSet::ComputeActuator(const mjModel* m, mjData* d, int instance,
                                Plugin& plugin) {
  // Flags changed after the load: the passive stage, which the actuators'
  // forces need, did not run.
  if (!RunsPassiveStage(m)) [[unlikely]]
    RefuseWithoutPassiveStage(source_);
  // The first finwing actuator solves, before any servo writes its force.
  if (instance == first_actuator_instance_ && solver_->InActuationStage(m)) {
    solver_->Solve(m, d);
  }
  plugin.Compute(m, d, kActuator);
}

PluginSet* PluginSet::Of(const mjModel* m, const mjData* d) {
  const int first = FirstFinwingInstance(m);
  if (first < 0) return nullptr;
  const InstanceHandle* handle = FindInstanceHandle(d, first);
  return handle ? handle->set.get() : nullptr;
}

std::shared_ptr<PluginSet> PluginSet::Build(const mjModel* m) {
  std::shared_ptr<PluginSet> set(new PluginSet());
  set->source_ = !tls_source.empty() ? tls_source
                                     : "model '" + std::string(m->names) + "'";
  // The medium first: the foils read it when they are configured.
  for (int i = 0; i < m->nplugin; ++i) {
    const PluginClass* cls = FindPluginClass(m->plugin[i]);
    if (!cls) continue;
    if (set->first_instance_ < 0) set->first_instance_ = i;
    set->last_instance_ = i;
    if (cls->name != "finwing.medium") continue;
    const std::string where = set->Where(m, i, *cls);
    if (set->medium_) {
      throw ConfigError(where + ": a model has one finwing.medium instance");
    }
    Config config = InstanceConfig(m, i, *cls, where);
    set->medium_ = Medium::FromConfig(config);
    auto instance = std::make_unique<MediumPlugin>(*set->medium_, where);
    instance->SetNames(cls->name, InstanceName(m, i), i);
    set->medium_plugin_ = instance.get();
    set->instances_.push_back(std::move(instance));
  }
  if (set->first_instance_ >= 0 && !RunsPassiveStage(m)) {
    throw ConfigError(NoPassiveStageMessage(set->source_));
  }
  for (int i = 0; i < m->nplugin; ++i) {
    const PluginClass* cls = FindPluginClass(m->plugin[i]);
    if (cls && cls->name != "finwing.medium") set->Configure(m, i, *cls);
  }
  if (set->medium_ && !set->medium_->allow_mujoco_fluid &&
      (m->opt.density > 0 || m->opt.viscosity > 0)) {
    throw ConfigError(
        set->source_ +
        ": <option density/viscosity> turns on MuJoCo's own fluid model as "
        "well as finwing's; set density=\"0\" viscosity=\"0\" in <option>, or "
        "the key allow_mujoco_fluid=true of the finwing.medium instance to "
        "apply both");
  }
  for (auto& p : set->instances_) p->Link(*set);
  RefuseSharedObjects(set->source_, set->instances_);
  for (auto& p : set->instances_) {
    if (p->Capabilities() & kPassive) set->passive_.push_back(p.get());
    if (p->Capabilities() & kActuator && set->first_actuator_instance_ < 0) {
      set->first_actuator_instance_ = p->instance_id();
    }
  }
  std::stable_sort(
      set->passive_.begin(), set->passive_.end(),
      [](Plugin* a, Plugin* b) { return a->Stage() < b->Stage(); });
  set->solver_ = std::make_unique<AccelerationSolver>(m, *set);
  set->wrenches_.Reset(m);
  return set;
}

std::string PluginSet::Where(const mjModel* m, int instance,
                             const PluginClass& cls) const {
  return source_ + ": " + cls.name + " instance '" + InstanceName(m, instance) +
         "'";
}

void PluginSet::Configure(const mjModel* m, int instance,
                          const PluginClass& cls) {
  auto plugin = cls.factory();
  plugin->SetNames(cls.name, InstanceName(m, instance), instance);
  instances_.push_back(std::move(plugin));
  Config config = InstanceConfig(m, instance, cls, Where(m, instance, cls));
  instances_.back()->Init(m, config, *this);
}

const Medium& PluginSet::medium(const std::string& user) const {
  if (!medium_) {
    throw ConfigError(user +
                      ": needs the medium: a finwing.medium instance in "
                      "<extension>");
  }
  return *medium_;
}

Eigen::Vector3d PluginSet::medium_velocity() const {
  return medium_plugin_ ? medium_plugin_->velocity() : Eigen::Vector3d::Zero();
}

MediumPlugin& PluginSet::medium_plugin(const std::string& user) const {
  medium(user);
  return *medium_plugin_;
}

Plugin* PluginSet::FindAny(const std::string& instance) const {
  for (const auto& p : instances_) {
    if (p->instance_name() == instance) return p.get();
  }
  return nullptr;
}

void PluginSet::ComputePassive(const mjModel* m, mjData* d) {
  ++evaluation_;
  solver_->Command(m, d);
  for (Plugin* p : passive_) p->Compute(m, d, kPassive);
  wrenches_.ApplyTo(m, d, d->qfrc_passive);
  if (!solver_->InActuationStage(m)) solver_->Solve(m, d);
}

void PluginSet::SwitchingValues(std::vector<double>* out) const {
  out->clear();
  for (const auto& p : instances_) p->AppendSwitchingValues(out);
}

}  // namespace finwing
