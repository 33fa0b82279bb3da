// Rotational damping of a link that is not a foil (a peduncle's b_d,p of
// (3.49)): moment -b_d omega about the body's z axis, omega the body's
// absolute angular velocity. MuJoCo plugin "finwing.damper":
//   <instance name="ped1"><config key="body" value="ped1"/>
//     <config key="bd" value="0.01"/></instance>
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "plugins/host/plugin.h"

namespace finwing {

class DamperPlugin : public Plugin {
 public:
  static constexpr const char* kBody = "body";  // body name, required
  static constexpr const char* kBd = "bd";  // b_d [N m s/rad], [0, inf), req.

  void Init(const mjModel* m, Config& config,
            const PluginSet& plugins) override;
  static std::vector<std::string> Keys() { return {kBody, kBd}; }
  static constexpr unsigned kCapabilities = kPassive;
  unsigned Capabilities() const override { return kCapabilities; }
  void Compute(const mjModel* m, mjData* d, Capability capability) override;
  void Describe(std::ostream& os) const override;

  const Eigen::Vector3d& moment() const { return moment_; }

 private:
  const PluginSet* plugins_ = nullptr;
  int body_ = -1;
  std::string body_name_;
  double bd_ = 0;
  Eigen::Vector3d moment_ = Eigen::Vector3d::Zero();
};

}  // namespace finwing
