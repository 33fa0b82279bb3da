#include "plugins/host/dispatch.h"

#include <cstdio>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <unordered_map>

namespace finwing {
namespace {

struct DispatchTable {
  std::shared_mutex mutex;
  std::unordered_map<const mjData*, Attachment*> by_data;
  mjfGeneric previous = nullptr;
};

DispatchTable& Table() {
  static auto* table = new DispatchTable();
  return *table;
}

void PassiveCallback(const mjModel* m, mjData* d) {
  DispatchTable& table = Table();
  if (table.previous) table.previous(m, d);
  Attachment* attachment = nullptr;
  {
    std::shared_lock lock(table.mutex);
    auto it = table.by_data.find(d);
    if (it != table.by_data.end()) attachment = it->second;
  }
  if (!attachment) return;
  PluginSet* plugins = attachment->plugins();
  if (!attachment->hooked() && plugins->Has(kMassMatrix)) {
    attachment->CountUnhooked();
  }
  plugins->Compute(m, d, kPassive);
}

void ErrorHandler(const char* msg) { throw MujocoError(msg); }

void WarningHandler(const char* msg) {
  std::fprintf(stderr, "finwing: MuJoCo warning: %s\n", msg);
}

}  // namespace

void InstallPassiveCallback() {
  static std::once_flag once;
  std::call_once(once, [] {
    DispatchTable& table = Table();
    if (mjcb_passive != &PassiveCallback) table.previous = mjcb_passive;
    mjcb_passive = &PassiveCallback;
  });
}

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!mju_user_error) mju_user_error = &ErrorHandler;
    if (!mju_user_warning) mju_user_warning = &WarningHandler;
  });
}

Attachment::Attachment(const mjModel* /*m*/, mjData* d, PluginSet* plugins)
    : data_(d), plugins_(plugins) {
  InstallPassiveCallback();
  DispatchTable& table = Table();
  std::unique_lock lock(table.mutex);
  table.by_data[d] = this;
}

Attachment::~Attachment() {
  DispatchTable& table = Table();
  std::unique_lock lock(table.mutex);
  auto it = table.by_data.find(data_);
  if (it != table.by_data.end() && it->second == this) table.by_data.erase(it);
}

void Attachment::CountUnhooked() {
  if (unhooked_.fetch_add(1) == 0) {
    std::fprintf(stderr,
                 "finwing: %s: mj_step/mj_forward was called directly on a "
                 "model with added mass; the mass matrix lacks the added mass. "
                 "Step it with finwing::Simulation::Step().\n",
                 plugins_->source().c_str());
  }
}

}  // namespace finwing
