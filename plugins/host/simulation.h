// The simulation object: owns the mjModel, the mjData and the plugin
// instances, and steps them through a forward pass with the plugin hooks
// (added mass inside the mass matrix, the gait servo before actuation).
#pragma once

#include <mujoco/mujoco.h>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "plugins/host/dispatch.h"
#include "plugins/host/plugin_set.h"

namespace finwing {

enum class Integrator {
  kEuler,  // semi-implicit Euler (MuJoCo's mj_Euler on the hooked pass)
  kRK4,    // classical 4th-order Runge-Kutta, every stage hooked
};

// A run that diverged: the message names the time, the joint and the likely
// cause.
class SimulationError : public std::runtime_error {
 public:
  SimulationError(const std::string& what, double time)
      : std::runtime_error(what), time_(time) {}
  double time() const { return time_; }

 private:
  double time_;
};

class Simulation {
 public:
  // Loads an MJCF file. Throws ConfigError naming the file on any problem.
  static std::unique_ptr<Simulation> Load(const std::string& path);
  // Loads MJCF text; `label` stands for the file name in messages. Files
  // the text references (meshes) are read relative to `base_dir`, as they
  // would be relative to the directory of an MJCF file.
  static std::unique_ptr<Simulation> FromXml(const std::string& xml,
                                             const std::string& label,
                                             const std::string& base_dir = "");
  // Copies `m` (the caller keeps it); used to run many copies of one model.
  static std::unique_ptr<Simulation> FromModel(const mjModel* m,
                                               const std::string& source);

  Simulation(mjModel* owned_model, const std::string& source);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const mjModel* model() const { return m_; }
  mjModel* mutable_model() { return m_; }
  mjData* data() { return d_; }
  const mjData* data() const { return d_; }
  PluginSet& plugins() { return *plugins_; }
  const PluginSet& plugins() const { return *plugins_; }
  const std::string& source() const { return plugins_->source(); }

  Integrator integrator() const { return integrator_; }
  void set_integrator(Integrator integrator) { integrator_ = integrator; }
  double timestep() const { return m_->opt.timestep; }
  void set_timestep(double dt) { m_->opt.timestep = dt; }

  // The hooked forward pass (mj_forward with the plugin hooks).
  void Forward(bool sensors = true);
  // One time step with the chosen integrator. Throws SimulationError when the
  // state stops being finite or MuJoCo raises a warning (mjData.warning).
  void Step();
  // mj_resetData plus the plugins' reset (clears the warnings too).
  void Reset();

  // Called inside Step() right after the forward pass at the step's initial
  // state: forces, accelerations and sensors then belong to d->time exactly
  // (for recording). Empty to remove.
  void set_step_observer(std::function<void()> observer) {
    observer_ = std::move(observer);
  }

  // Passive evaluations that bypassed the hooked pipeline (see Attachment).
  long unhooked_evaluations() const {
    return attachment_->unhooked_evaluations();
  }

 private:
  void StepEuler();
  void StepRK4();
  void CheckFinite(const char* stage) const;
  // Throws SimulationError for a warning raised since the last check.
  void CheckWarnings(const char* stage);

  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::unique_ptr<PluginSet> plugins_;
  std::unique_ptr<Attachment> attachment_;
  Integrator integrator_ = Integrator::kRK4;
  // mjData.warning[i].number when CheckWarnings last looked.
  int warnings_seen_[mjNWARNING] = {};
  std::function<void()> observer_;
  // RK4 scratch: stage states X (qpos, qvel, act), rates F (qacc, act_dot).
  std::vector<mjtNum> rk_x_[4];
  std::vector<mjtNum> rk_f_[4];
  std::vector<mjtNum> rk_dx_;
};

// Name of the joint owning dof `dof`, or "dof N".
std::string DofName(const mjModel* m, int dof);

}  // namespace finwing
