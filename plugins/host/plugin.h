// The plugin class: the shape of MuJoCo's later mjpPlugin (init / compute /
// destroy, named instances, key=value configuration) so that a port to the
// engine-plugin API of MuJoCo >= 2.3 is a thin adapter.
#pragma once

#include <mujoco/mujoco.h>

#include <ostream>
#include <string>

#include "plugins/host/config.h"

namespace finwing {

class PluginSet;

// What a plugin computes; mirrors mjtPluginCapabilityBit.
enum Capability : unsigned {
  kPassive = 1u << 0,     // adds to qfrc_passive (from mjcb_passive)
  kMassMatrix = 1u << 1,  // adds to qM between mj_crb and mj_factorM
  kControl = 1u << 2,     // writes ctrl before mj_fwdActuation
};

class Plugin {
 public:
  virtual ~Plugin() = default;  // mjpPlugin.destroy

  // mjpPlugin.init: read the configuration strictly and resolve names in the
  // model. Throw ConfigError on any bad value. `plugins` gives the medium and
  // the instances initialised before this one.
  virtual void Init(const mjModel* m, Config& config,
                    const PluginSet& plugins) = 0;
  // Called once every instance is initialised, to find the instances this one
  // works with (the downwash plugin finds its foils).
  virtual void Link(PluginSet& /*plugins*/) {}
  virtual unsigned Capabilities() const = 0;
  // Evaluation order within a capability: lower first. Flow (downwash) runs
  // before the forces that use it.
  virtual int Stage() const { return 0; }
  virtual void Reset(const mjModel* /*m*/, mjData* /*d*/) {}
  // mjpPlugin.compute for one capability bit.
  virtual void Compute(const mjModel* m, mjData* d, Capability capability) = 0;
  // The resolved parameters with their units, one per line (finwing validate).
  virtual void Describe(std::ostream& os) const = 0;

  const std::string& class_name() const { return class_name_; }
  const std::string& instance_name() const { return instance_name_; }
  void SetNames(std::string class_name, std::string instance_name) {
    class_name_ = std::move(class_name);
    instance_name_ = std::move(instance_name);
  }

 private:
  std::string class_name_;
  std::string instance_name_;
};

}  // namespace finwing
