// The plugin class behind each of finwing's MuJoCo engine plugins. MuJoCo
// creates the instances (mjpPlugin.init, one per <instance> and mjData);
// finwing builds one C++ object per instance, configured strictly from the
// instance's <config> keys, and evaluates all instances of one mjData
// together, in stage order (plugins/host/plugin_set.h).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <ostream>
#include <string>
#include <vector>

#include "plugins/config/config.h"

namespace finwing {

class PluginSet;

// The objects an instance takes for itself: no other instance of its class
// may name one of them too (plugins/host/plugin_set.cc refuses the model).
struct ExclusiveUses {
  std::vector<std::string> objects;  // "foil 'fin1'", "site 'fin1_qc'"
  std::string verb;                  // "act on", "sit on"
  std::string if_shared;             // what sharing one would do
};

// What a plugin computes.
enum Capability : unsigned {
  kPassive = 1u << 0,   // adds to qfrc_passive (mj_passive)
  kActuator = 1u << 1,  // writes actuator_force of its plugin actuators
  kSensor = 1u << 2,    // writes sensordata of its plugin sensors (mjSTAGE_ACC)
};

class Plugin {
 public:
  virtual ~Plugin() = default;

  // Read the configuration strictly and resolve names in the model. Throw
  // ConfigError on any bad value. `plugins` gives the medium and the
  // instances initialised before this one.
  virtual void Init(const mjModel* m, Config& config,
                    const PluginSet& plugins) = 0;
  // Called once every instance is initialised, to find the instances this one
  // works with (the downwash plugin finds its foils).
  virtual void Link(PluginSet& /*plugins*/) {}
  // What this instance takes for itself; valid after Init.
  virtual ExclusiveUses Exclusive() const { return {}; }
  virtual unsigned Capabilities() const = 0;
  // Evaluation order of the passive forces: lower first. Flow (downwash) runs
  // before the forces that use it.
  virtual int Stage() const { return 0; }
  // mj_resetData: puts the model's values into state() (a gait set at run
  // time goes back to the model's) and forgets any cached evaluation.
  virtual void Reset() {}
  // Takes over the settings another instance of the same class changed at
  // run time outside state() (the vibration's inputs), when MuJoCo copies an
  // mjData.
  virtual void CopySettingsFrom(const Plugin& /*other*/) {}
  virtual void Compute(const mjModel* m, mjData* d, Capability capability) = 0;
  // The resolved parameters with their units, one per line (finwing validate).
  virtual void Describe(std::ostream& os) const = 0;
  // Appends values, of the last evaluation, whose sign changes where the
  // force law has a kink in time (a foil's flow crossing its chord, the |.|
  // of (3.16)). The stepper ends a step there (docs/timestep.md).
  virtual void AppendSwitchingValues(std::vector<double>* /*out*/) const {}

  // The MuJoCo plugin name ("finwing.foil"), the instance name and its index
  // in mjModel.plugin.
  const std::string& class_name() const { return class_name_; }
  const std::string& instance_name() const { return instance_name_; }
  int instance_id() const { return instance_id_; }
  void SetNames(std::string class_name, std::string instance_name,
                int instance_id) {
    class_name_ = std::move(class_name);
    instance_name_ = std::move(instance_name);
    instance_id_ = instance_id;
  }

  // The instance's values in mjData.plugin_state (PluginClass::state_size of
  // them), where MuJoCo's state functions reach them: mj_getState and
  // mj_setState (mjSTATE_PLUGIN, part of mjSTATE_FULLPHYSICS), mj_copyData
  // and mj_resetData (through Reset). nullptr for a class without state and
  // for a set built without mjData.
  mjtNum* state() const { return state_; }
  void BindState(mjtNum* state) { state_ = state; }

 private:
  std::string class_name_;
  std::string instance_name_;
  int instance_id_ = -1;
  mjtNum* state_ = nullptr;
};

}  // namespace finwing

namespace finwing {

// A plugin whose force has a part proportional to the accelerations,
// -A(q) qacc (the added mass): the acceleration solver moves that part to
// the left of the equations of motion, (M + A) qacc = f.
class AccelerationForce {
 public:
  virtual ~AccelerationForce() = default;
  // Adds A(q) (nv x nv, symmetric) to `a`. Needs the positions computed.
  virtual void AddMassMatrix(const mjModel* m, const mjData* d,
                             Eigen::MatrixXd* a) = 0;
};

// A plugin that prescribes the accelerations of some dofs and supplies the
// generalized forces on them that achieve it (the gait servo).
class PrescribedDofs {
 public:
  virtual ~PrescribedDofs() = default;
  virtual const std::vector<int>& dofs() const = 0;
  // The actuators through which the forces act (one per dof).
  virtual const std::vector<int>& actuators() const = 0;
  // The commanded accelerations of dofs(), at the current state and time.
  virtual void CommandedAccelerations(const mjModel* m, const mjData* d,
                                      Eigen::VectorXd* a_cmd) const = 0;
  // The generalized forces on dofs() that the solver found.
  virtual void SetForces(const Eigen::Ref<const Eigen::VectorXd>& tau) = 0;
};

}  // namespace finwing
