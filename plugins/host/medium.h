// The fluid medium of a model: the one instance of MuJoCo plugin
// "finwing.medium" (keys density, velocity, viscosity, allow_mujoco_fluid).
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "plugins/config/config.h"
#include "plugins/host/plugin.h"

namespace finwing {

struct Medium {
  // Configuration keys (units in the comment; ranges enforced when parsed).
  static constexpr const char* kDensity = "density";      // rho [kg/m^3] > 0
  static constexpr const char* kVelocity = "velocity";    // v_inf [m/s] x,y,z
  static constexpr const char* kViscosity = "viscosity";  // nu [m^2/s] > 0
  // true accepts a model that also turns on MuJoCo's own fluid model
  // (option density/viscosity > 0); both forces are then applied.
  static constexpr const char* kAllowMujocoFluid = "allow_mujoco_fluid";

  double density = 0;                                  // required
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // default still fluid
  // Kinematic viscosity, only used for Reynolds numbers; NaN when not given.
  double viscosity = std::numeric_limits<double>::quiet_NaN();
  bool allow_mujoco_fluid = false;

  static std::vector<std::string> Keys() {
    return {kDensity, kVelocity, kViscosity, kAllowMujocoFluid};
  }
  static Medium FromConfig(Config& config);
  void Describe(std::ostream& os) const;
};

// The finwing.medium instance of one mjData. The free-stream velocity the
// forces use lives in its plugin_state (3 values, v_inf x, y, z), so that a
// velocity set at run time (SetVelocity, `finwing tunnel` per Reynolds
// number) is part of the state MuJoCo saves and copies, and mj_resetData
// puts the model's velocity back.
class MediumPlugin : public Plugin {
 public:
  static constexpr int kStateSize = 3;
  MediumPlugin(const Medium& medium, std::string where)
      : medium_(medium), where_(std::move(where)) {}
  void Init(const mjModel*, Config&, const PluginSet&) override {}
  unsigned Capabilities() const override { return 0; }
  void Compute(const mjModel*, mjData*, Capability) override {}
  void Reset() override;
  // The model's medium and the live velocity.
  void Describe(std::ostream& os) const override;

  const Medium& model_medium() const { return medium_; }
  // v_inf [m/s] of this mjData: the model's until SetVelocity.
  Eigen::Vector3d velocity() const;
  // Throws ConfigError, naming key 'velocity', for a component that is not
  // finite.
  void SetVelocity(const Eigen::Vector3d& v_inf);

 private:
  Medium medium_;
  std::string where_;
};

}  // namespace finwing
