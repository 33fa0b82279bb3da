#include "plugins/host/instance_handles.h"

#include <atomic>
#include <cstdint>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace finwing {
namespace {

struct DataHandles {
  std::vector<std::unique_ptr<InstanceHandle>> instances;  // m->nplugin
  const mjtNum* state_begin = nullptr;                     // d->plugin_state
  const mjtNum* state_end = nullptr;
};

struct Registry {
  std::mutex mutex;
  // Node-based: an entry stays put while others come and go.
  std::unordered_map<const mjData*, DataHandles> by_data;
  // Changes whenever an entry does, so that a cached entry is never one
  // whose mjData was destroyed (and its address reused).
  std::atomic<uint64_t> epoch{0};
};

Registry& TheRegistry() {
  static auto* registry = new Registry();
  return *registry;
}

}  // namespace

void AddInstanceHandle(const mjModel* m, const mjData* d, int instance,
                       std::unique_ptr<InstanceHandle> handle) {
  Registry& r = TheRegistry();
  std::lock_guard lock(r.mutex);
  DataHandles& entry = r.by_data[d];
  if (entry.instances.empty()) {
    entry.instances.resize(m->nplugin);
    entry.state_begin = d->plugin_state;
    entry.state_end = d->plugin_state + m->npluginstate;
  }
  entry.instances[instance] = std::move(handle);
  r.epoch.fetch_add(1, std::memory_order_release);
}

void RemoveInstanceHandle(const mjData* d, int instance) {
  Registry& r = TheRegistry();
  std::unique_ptr<InstanceHandle> gone;  // destroyed outside the lock
  std::lock_guard lock(r.mutex);
  const auto it = r.by_data.find(d);
  if (it == r.by_data.end()) return;
  // cppcheck-suppress unreadVariable ; held for its destructor
  gone = std::move(it->second.instances[instance]);
  bool empty = true;
  for (const auto& h : it->second.instances) empty = empty && !h;
  if (empty) r.by_data.erase(it);
  r.epoch.fetch_add(1, std::memory_order_release);
}

const InstanceHandle* FindInstanceHandle(const mjData* d, int instance) {
  struct Cache {
    const mjData* d = nullptr;
    uint64_t epoch = 0;
    const DataHandles* entry = nullptr;
  };
  thread_local Cache cache;
  Registry& r = TheRegistry();
  const uint64_t epoch = r.epoch.load(std::memory_order_acquire);
  if (cache.d != d || cache.epoch != epoch || !cache.entry) {
    std::lock_guard lock(r.mutex);
    const auto it = r.by_data.find(d);
    cache = {d, epoch, it == r.by_data.end() ? nullptr : &it->second};
    if (!cache.entry) return nullptr;
  }
  return cache.entry->instances[instance].get();
}

const InstanceHandle* FindInstanceHandleByState(const mjtNum* state,
                                                int instance) {
  Registry& r = TheRegistry();
  std::lock_guard lock(r.mutex);
  for (const auto& [d, entry] : r.by_data) {
    if (entry.state_begin && state >= entry.state_begin &&
        state <= entry.state_end) {
      return entry.instances[instance].get();
    }
  }
  return nullptr;
}

}  // namespace finwing
