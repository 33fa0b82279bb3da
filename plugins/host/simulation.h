// The simulation object: owns the mjModel and the mjData (whose plugin
// instances MuJoCo creates), and steps them with plain mj_step semantics:
// mj_forward, then MuJoCo's Euler or RK4. The hooked stepper (added mass
// inside MuJoCo's mass matrix) is kept for models with active constraints,
// where only it gives the constraint solver the added mass. At load it
// switches off the pipeline stages the model can never need
// (plugins/host/stages.h), which changes no result.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "plugins/host/mujoco_errors.h"
#include "plugins/host/plugin_set.h"

namespace finwing {

enum class Integrator {
  kEuler,  // MuJoCo's semi-implicit Euler (mj_Euler)
  kRK4,    // classical 4th-order Runge-Kutta (MuJoCo's mj_RungeKutta)
};

// The integrators by MuJoCo's names of <option integrator>, the one
// spelling of every finwing key "integrator".
const std::vector<std::pair<std::string, Integrator>>& IntegratorNames();
// "RK4" | "Euler" -> Integrator; throws ConfigError "WHERE: expected one of
// {RK4, Euler}, got 'NAME'".
Integrator ParseIntegrator(const std::string& name, const std::string& where);

enum class Stepper {
  // mj_forward, then mj_Euler / mj_RungeKutta: exactly what mj_step does.
  // The plugins supply the added mass as a passive force (accelerations.h).
  kMuJoCo,
  // finwing's own forward pass with the added mass inside MuJoCo's mass
  // matrix (between mj_makeM and mj_factorM), and its own RK4 on it. Gives
  // the same motion to round-off on unconstrained models; with active
  // constraints only it gives the constraint solver the added mass.
  kHooked,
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
  // The stages switched off at load stay off: a change that needs one (a
  // joint limit, damping, a contact) needs a model loaded with it.
  mjModel* mutable_model() { return m_; }
  mjData* data() { return d_; }
  const mjData* data() const { return d_; }
  PluginSet& plugins() { return *plugins_; }
  const PluginSet& plugins() const { return *plugins_; }
  const std::string& source() const { return source_; }

  Integrator integrator() const;
  void set_integrator(Integrator integrator);
  Stepper stepper() const { return stepper_; }
  void set_stepper(Stepper stepper);
  double timestep() const { return m_->opt.timestep; }
  void set_timestep(double dt) { m_->opt.timestep = dt; }
  // The model's own <option timestep>, whatever set_timestep did since: the
  // upper bound of the time-step policy (runner/run/timestep_policy.h).
  double model_timestep() const { return model_timestep_; }

  // mj_forward, or the hooked forward pass under Stepper::kHooked.
  void Forward(bool sensors = true);
  // The mass matrix at the current positions with the added mass, M + A
  // (nv x nv); valid after Forward.
  Eigen::MatrixXd MassMatrix();
  // One time step with the chosen integrator. Throws SimulationError when the
  // state stops being finite or MuJoCo raises a warning (mjData.warning).
  void Step();
  // A fresh run with the settings made at run time: mj_resetData (which
  // calls the plugins' Reset), keeping the finwing instances' plugin_state
  // (the gait of GaitServoPlugin::SetGait, the medium's velocity); clears
  // the warnings too.
  void Reset();

  // Whether an RK4 step across a kink of a force law (a switching value of
  // Plugin::AppendSwitchingValues changes sign) is taken again in parts that
  // end at the kinks, so that RK4 keeps its order there (docs/timestep.md).
  // On by default.
  bool locate_kinks() const { return locate_kinks_; }
  void set_locate_kinks(bool on) { locate_kinks_ = on; }
  // The steps taken in parts since the simulation was made.
  long split_steps() const { return split_steps_; }

  // Called inside Step() right after the forward pass at the step's initial
  // state: forces, accelerations and sensors then belong to d->time exactly
  // (for recording). Empty to remove.
  void set_step_observer(std::function<void()> observer) {
    observer_ = std::move(observer);
  }
  // Whether Step() evaluates the sensors at the step's initial state, as
  // mj_step does (the default). A caller that reads no sensordata while
  // stepping turns them off: the motion is the same, the step cheaper.
  void set_step_sensors(bool on) { step_sensors_ = on; }

 private:
  void HookedForward(bool sensors);
  // One step of m_->opt.timestep from the forward pass at the current state.
  void StepRK4();
  void StepHookedRK4();
  // StepRK4, then again in parts if a kink was crossed (simulation_kinks.cc).
  void StepLocatingKinks();
  // The state and rates at the start of a part of a step, and back.
  void SaveStepStart();
  void LoadStepStart();
  void CheckFinite(const char* stage) const;
  // Throws SimulationError for a warning raised since the last check.
  void CheckWarnings(const char* stage);

  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::string source_;
  double model_timestep_ = 0;
  PluginSet* plugins_ = nullptr;           // owned by d_'s plugin instances
  std::shared_ptr<PluginSet> no_plugins_;  // a model without finwing plugins
  Stepper stepper_ = Stepper::kMuJoCo;
  // mjData.warning[i].number when CheckWarnings last looked.
  int warnings_seen_[mjNWARNING] = {};
  std::function<void()> observer_;
  bool locate_kinks_ = true;
  long split_steps_ = 0;
  // Some other library's plugin keeps a state that a step advances (finwing's
  // plugin_state holds settings only), which a step taken again cannot undo.
  bool plugin_state_advances_ = false;
  // Kink location scratch: switching values at the start of a part, at the
  // step's end and at a part's end, the values whose kink is behind, the
  // start state (qpos, qvel, act) of a part and its rates (qacc, act_dot).
  std::vector<double> switching_start_, switching_end_, switching_part_;
  std::vector<bool> kink_handled_;
  std::vector<mjtNum> start_state_, start_rate_;
  bool step_sensors_ = true;
  // RK4 scratch: stage states X (qpos, qvel, act), rates F (qacc, act_dot).
  std::vector<mjtNum> rk_x_[4];
  std::vector<mjtNum> rk_f_[4];
  std::vector<mjtNum> rk_dx_;
};

// Name of the joint owning dof `dof`, or "dof N".
std::string DofName(const mjModel* m, int dof);

}  // namespace finwing
