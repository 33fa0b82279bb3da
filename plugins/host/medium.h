// The fluid medium of a model: the one instance of MuJoCo plugin
// "finwing.medium" (keys density, velocity, viscosity, allow_mujoco_fluid).
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "plugins/config/config.h"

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

}  // namespace finwing
