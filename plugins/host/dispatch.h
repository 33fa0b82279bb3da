// Dispatch from MuJoCo's global mjcb_passive to the plugins of the mjData
// being evaluated. Several models in several threads work at once; a
// callback the program installed before finwing keeps running (first).
#pragma once

#include <mujoco/mujoco.h>

#include <atomic>
#include <memory>

#include "plugins/host/plugin_set.h"

namespace finwing {

// While alive, mjcb_passive runs `plugins` for `d` (any pipeline: mj_step,
// mj_forward, or finwing's hooked one).
class Attachment {
 public:
  Attachment(const mjModel* m, mjData* d, PluginSet* plugins);
  ~Attachment();
  Attachment(const Attachment&) = delete;
  Attachment& operator=(const Attachment&) = delete;

  // Set by finwing::Simulation while it runs its hooked pipeline on d.
  void set_hooked(bool hooked) { hooked_ = hooked; }
  bool hooked() const { return hooked_; }
  // Passive evaluations of a model with added mass that did not come through
  // the hooked pipeline (plain mj_step / mj_forward): the mass matrix then
  // lacks the added mass. Reported once on stderr, counted here.
  long unhooked_evaluations() const { return unhooked_.load(); }

  PluginSet* plugins() const { return plugins_; }
  void CountUnhooked();

 private:
  mjData* data_;
  PluginSet* plugins_;
  bool hooked_ = false;
  std::atomic<long> unhooked_{0};
};

// Installs mjcb_passive (idempotent); Attachment calls it.
void InstallPassiveCallback();

// Routes mju_error to a C++ exception (finwing::MujocoError) and collects
// mju_warning text instead of writing MUJOCO_LOG.TXT. Idempotent.
void InstallMujocoHandlers();

class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace finwing
