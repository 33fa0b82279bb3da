// A model file prepared for the wind tunnel: checked once (a balance plugin,
// one gait servo, a medium with a viscosity), then compiled once per
// Reynolds number with the free stream U = Re nu / c (Table 5.2), in two
// variants: flapping (the model's gait, frequency set per point) and held
// (f = 0: the wings at rest at the time-mean of their flapping path). The
// compiled models are shared read-only by the worker threads.
#pragma once

#include <mujoco/mujoco.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace finwing::tunnel {

class TunnelModel {
 public:
  // Loads `path` and reads the test description from its balance plugin.
  // Throws ConfigError naming the file.
  explicit TunnelModel(const std::string& path);
  ~TunnelModel();
  TunnelModel(const TunnelModel&) = delete;
  TunnelModel& operator=(const TunnelModel&) = delete;

  // Compiles the variants for each Reynolds number (each > 0).
  void Prepare(const std::vector<double>& re_values);
  // The compiled variant for `re` (one of the prepared values).
  const mjModel* Flapping(double re) const;
  const mjModel* Held(double re) const;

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
  const mjModel* Find(const std::map<double, mjModel*>& models,
                      double re) const;
  std::string path_, xml_, sha256_;
  double area_ = 0, chord_ = 0, density_ = 0, viscosity_ = 0;
  double alpha_min_ = 0, alpha_max_ = 0, mass_ = 0, rest_ = 0;
  std::string servo_instance_;                       // the gait servo's name
  std::map<std::string, std::string> servo_config_;  // its keys, held wings
  std::map<double, mjModel*> flapping_, held_;
};

}  // namespace finwing::tunnel
