// A model file prepared for the wind tunnel: checked and compiled once (a
// balance plugin, one gait servo, a medium with a viscosity). Each test
// point runs on a copy of the one compiled model, which the worker threads
// share read-only; the point sets on its own mjData the free stream
// U = Re nu / c of its Reynolds number (Table 5.2), as the medium's
// run-time velocity, and its gait: the model's at the point's frequency
// (flapping), or the wings held at rest at the time-mean of their flapping
// path (f = 0).
#pragma once

#include <mujoco/mujoco.h>

#include <map>
#include <string>

namespace finwing::tunnel {

class TunnelModel {
 public:
  // Loads `path` and reads the test description from its balance plugin.
  // Throws ConfigError naming the file.
  explicit TunnelModel(const std::string& path);
  ~TunnelModel();
  TunnelModel(const TunnelModel&) = delete;
  TunnelModel& operator=(const TunnelModel&) = delete;

  // The compiled model, at the model's medium and gait.
  const mjModel* model() const { return model_; }
  // The gait keys of the held wings (GaitServoPlugin::ReplaceGait).
  const std::map<std::string, std::string>& held_gait() const {
    return held_gait_;
  }

  const std::string& path() const { return path_; }
  const std::string& sha256() const { return sha256_; }
  double area() const { return area_; }            // S [m^2]
  double chord() const { return chord_; }          // c [m]
  double density() const { return density_; }      // rho [kg/m^3]
  double viscosity() const { return viscosity_; }  // nu [m^2/s]
  double alpha_min() const { return alpha_min_; }  // [rad]
  double alpha_max() const { return alpha_max_; }  // [rad]
  double mass() const { return mass_; }            // the model's mass [kg]
  double rest_angle() const { return rest_; }      // held flapping angle [rad]
  // The free stream of Table 5.2's Reynolds number: U = Re nu / c [m/s].
  double Speed(double re) const { return re * viscosity_ / chord_; }

 private:
  std::string path_, sha256_;
  double area_ = 0, chord_ = 0, density_ = 0, viscosity_ = 0;
  double alpha_min_ = 0, alpha_max_ = 0, mass_ = 0, rest_ = 0;
  std::map<std::string, std::string> held_gait_;
  mjModel* model_ = nullptr;
};

}  // namespace finwing::tunnel
