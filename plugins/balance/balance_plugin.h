// The wind-tunnel balance (Sec. 5.1.2): a six-axis force/torque sensor
// between the tunnel's strut (the world) and the sting that holds the model.
// MuJoCo plugin "finwing.balance":
//   <instance name="balance"><config key="site" value="balance"/>
//     <config key="model_body" value="fuselage"/> ...</instance>
//
// Why a plugin: the foil plugins add their loads to qfrc_passive, a vector of
// generalized forces. MuJoCo's force and torque sensors read cfrc_int, which
// mj_rnePostConstraint computes from the bodies' accelerations and cfrc_ext
// (xfrc_applied and contacts) only, so a load in qfrc_passive never reaches
// them: the part of a wing's lift carried by the flapping hinge's constraint,
// and all of the load on a body welded to the sting (the tail), would be
// missing from the reading. cfrc_int of the sting is the sum over its subtree
// of the bodies' inertial forces minus their external forces; the balance, a
// sensor plugin evaluated after MuJoCo's own sensors, subtracts from the
// readings of the force and torque sensors on its site what cfrc_ext lacks:
// every listed foil's wrench, moved to the site and rotated into its frame.
// The sensors then report the full interaction force of the strut on the
// sting, as the Mini40 does. The dynamics are those of the foils' forces in
// qfrc_passive; the balance writes nothing else and keeps no state.
//
// The other keys describe the test, for `finwing tunnel`: the reference area
// and chord of the coefficients and the sting's range of angles of attack.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "plugins/foil/foil_plugin.h"
#include "plugins/host/plugin.h"

namespace finwing {

class BalancePlugin : public Plugin {
 public:
  // The sensor site, on the sting (a body without joints whose subtree holds
  // the model). A force sensor (and usually a torque sensor) must sit on it.
  // Required.
  static constexpr const char* kSite = "site";
  // Foil instances whose loads the balance must see; default every foil. Each
  // must be on a body in the subtree of the site's body.
  static constexpr const char* kFoils = "foils";
  // The body whose pose relative to the sting is the angle of attack (the
  // fuselage; the root chord lies along its x axis). Required.
  static constexpr const char* kModelBody = "model_body";
  // Reference area S [m^2] and chord c [m] of the coefficients, (0, inf).
  static constexpr const char* kArea = "area";
  static constexpr const char* kChord = "chord";
  // The sting's range of angles of attack [deg], "min,max" in [-90, 90];
  // default -20,60.
  static constexpr const char* kAlphaRangeDeg = "alpha_range_deg";

  void Init(const mjModel* m, Config& config,
            const PluginSet& plugins) override;
  void Link(PluginSet& plugins) override;
  static std::vector<std::string> Keys() {
    return {kSite, kFoils, kModelBody, kArea, kChord, kAlphaRangeDeg};
  }
  static constexpr unsigned kCapabilities = kSensor;
  unsigned Capabilities() const override { return kCapabilities; }
  // Adds the foils' loads of this forward pass to the site's force and
  // torque readings.
  void Compute(const mjModel* m, mjData* d, Capability capability) override;
  void Describe(std::ostream& os) const override;

  int site() const { return site_; }
  int model_body() const { return model_body_; }
  double area() const { return area_; }
  double chord() const { return chord_; }
  double alpha_min() const { return alpha_min_; }  // [rad]
  double alpha_max() const { return alpha_max_; }  // [rad]
  const std::vector<FoilPlugin*>& foils() const { return foils_; }

  // The load the model puts on the strut, in the world frame, from the
  // sensors of the last forward pass with sensors: force [N] and moment about
  // the site [N m]. MuJoCo's sensors give the strut's force on the sting
  // (cfrc_int); the load is its opposite.
  Eigen::Vector3d LoadForce(const mjData* d) const;
  Eigen::Vector3d LoadMoment(const mjData* d) const;

 private:
  std::vector<std::string> foil_names_;
  std::vector<FoilPlugin*> foils_;
  std::string site_name_, model_body_name_, where_;
  int site_ = -1, sting_ = -1, model_body_ = -1;
  int force_adr_ = -1, torque_adr_ = -1;
  double area_ = 0, chord_ = 0;
  double alpha_min_ = 0, alpha_max_ = 0;
  const mjModel* model_ = nullptr;
};

}  // namespace finwing
