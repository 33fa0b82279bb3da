// The finwing plugin instances of one mjData. MuJoCo initialises each
// instance through mjpPlugin.init; the first finwing instance of a model
// builds the whole set (every instance configured, then linked) and the
// others join it. In mj_passive, the last finwing instance evaluates all
// passive forces in stage order and then solves for the accelerations with
// the added mass and the gait servo (plugins/host/accelerations.h), so that
// plain mj_step moves the model as the full equations of motion say.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plugins/host/body_wrenches.h"
#include "plugins/host/medium.h"
#include "plugins/host/plugin.h"

namespace finwing {

class AccelerationSolver;
struct PluginClass;

// The fish morphology a model was generated from, kept as metadata in
// <custom><text name="finwing:morphology" data="..."/> (read by the runner and
// the analytic model, not by plugins).
inline constexpr const char* kMorphologyText = "finwing:morphology";
inline constexpr const char* kPluginPrefix = "finwing.";

// While alive, configuration messages of models built on this thread name
// `source` (usually the file name); otherwise they name the model.
class ScopedModelSource {
 public:
  explicit ScopedModelSource(const std::string& source);
  ~ScopedModelSource();
  ScopedModelSource(const ScopedModelSource&) = delete;
  ScopedModelSource& operator=(const ScopedModelSource&) = delete;

 private:
  std::string previous_;
};

// The message of the last instance set that failed to build on this thread
// (MuJoCo itself only says "plugin->init failed"); empty after Take.
std::string TakeLastInitError();

class PluginSet {
 public:
  // mjpPlugin callbacks (plugins/host/registry.cc).
  static int InitInstance(const mjModel* m, mjData* d, int instance);
  static void DestroyInstance(mjData* d, int instance);
  static void CopyInstance(mjData* dest, const mjModel* m, const mjData* src,
                           int instance);
  static void ResetInstance(const mjtNum* state, int instance);
  static void ComputeInstance(const mjModel* m, mjData* d, int instance,
                              int capability);

  // The set of d; nullptr when m has no finwing plugin.
  static PluginSet* Of(const mjModel* m, const mjData* d);

  // Builds every finwing instance of m. Throws ConfigError.
  static std::shared_ptr<PluginSet> Build(const mjModel* m);
  ~PluginSet();

  const std::string& source() const { return source_; }
  bool has_medium() const { return medium_.has_value(); }
  // The model's medium; throws ConfigError naming `user` when the model has
  // none.
  const Medium& medium(const std::string& user) const;
  // The medium instance of this mjData, whose velocity may be set at run
  // time; throws ConfigError naming `user` when the model has none.
  MediumPlugin& medium_plugin(const std::string& user) const;
  // The free-stream velocity v_inf [m/s] the forces use now (zero without a
  // medium).
  Eigen::Vector3d medium_velocity() const;

  const std::vector<std::unique_ptr<Plugin>>& instances() const {
    return instances_;
  }
  Plugin* FindAny(const std::string& instance) const;
  template <class T>
  T* Find(const std::string& instance) const {
    return dynamic_cast<T*>(FindAny(instance));
  }
  template <class T>
  std::vector<T*> All() const {
    std::vector<T*> out;
    for (const auto& p : instances_) {
      if (auto* t = dynamic_cast<T*>(p.get())) out.push_back(t);
    }
    return out;
  }

  // Every passive force of finwing, in stage order, then (unless the solver
  // runs in the actuation stage) the accelerations with added mass and the
  // servo's torques.
  [[gnu::noinline]] void ComputePassive(const mjModel* m, mjData* d);
  [[gnu::noinline]] void ComputeActuator(const mjModel* m, mjData* d,
                                         int instance, Plugin& plugin);
  // Every instance's switching values of the last evaluation, in instance
  // order (Plugin::AppendSwitchingValues); `out` is cleared first.
  void SwitchingValues(std::vector<double>* out) const;

  // Incremented before each passive evaluation; plugins use it to know
  // whether a cached quantity belongs to the current evaluation.
  uint64_t evaluation() const { return evaluation_; }

  // True while finwing's hooked stepper runs on this data: the mass matrix
  // then holds the added mass, and the passive forces hold no -A a term.
  bool hooked() const { return hooked_; }
  void set_hooked(bool hooked) { hooked_ = hooked; }
  // True while the acceleration solver evaluates the other actuators; the
  // servo then writes no force.
  bool measuring_other_actuators() const { return measuring_others_; }
  void set_measuring_other_actuators(bool on) { measuring_others_ = on; }
  // Where the passive plugins put their wrenches during ComputePassive:
  // evaluation scratch, hence mutable through the const set they hold.
  BodyWrenches& wrenches() const { return wrenches_; }
  AccelerationSolver& solver() { return *solver_; }
  const AccelerationSolver& solver() const { return *solver_; }

 private:
  PluginSet();
  // "SOURCE: finwing.foil instance 'fin1'", the prefix of its messages.
  std::string Where(const mjModel* m, int instance,
                    const PluginClass& cls) const;
  void Configure(const mjModel* m, int instance, const PluginClass& cls);

  std::string source_;
  std::optional<Medium> medium_;
  MediumPlugin* medium_plugin_ = nullptr;
  std::vector<std::unique_ptr<Plugin>> instances_;
  std::vector<Plugin*> passive_;      // in stage order
  int first_instance_ = -1;           // lowest index of a finwing instance
  int last_instance_ = -1;            // highest: evaluates the passive forces
  int first_actuator_instance_ = -1;  // lowest finwing actuator plugin
  uint64_t evaluation_ = 0;
  bool hooked_ = false;
  bool measuring_others_ = false;
  std::unique_ptr<AccelerationSolver> solver_;
  mutable BodyWrenches wrenches_;
};

}  // namespace finwing
