// Buoyancy of a submerged body: the force -rho V g (plugins/laws/buoyancy.h)
// at its centre of buoyancy, rho the medium's density, g MuJoCo's gravity.
// MuJoCo plugin "finwing.buoyancy":
//   <instance name="hull_buoyancy"><config key="body" value="hull"/>
//     <config key="volume" value="0.002"/>
//     <config key="cob" value="0,0,0.01"/></instance>
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "plugins/host/plugin.h"

namespace finwing {

class BuoyancyPlugin : public Plugin {
 public:
  static constexpr const char* kBody = "body";      // body name, required
  static constexpr const char* kVolume = "volume";  // V [m^3], (0, inf), req.
  static constexpr const char* kCob = "cob";  // p_BC [m], body frame, 0,0,0

  void Init(const mjModel* m, Config& config,
            const PluginSet& plugins) override;
  static std::vector<std::string> Keys() { return {kBody, kVolume, kCob}; }
  static constexpr unsigned kCapabilities = kPassive;
  unsigned Capabilities() const override { return kCapabilities; }
  void Compute(const mjModel* m, mjData* d, Capability capability) override;
  void Describe(std::ostream& os) const override;

  const Eigen::Vector3d& force() const { return force_W_; }

 private:
  const PluginSet* plugins_ = nullptr;
  int body_ = -1;
  std::string body_name_;
  double rho_ = 0;
  double volume_ = 0;
  Eigen::Vector3d p_BC_ = Eigen::Vector3d::Zero();  // centre of buoyancy
  Eigen::Vector3d force_W_ = Eigen::Vector3d::Zero();
};

}  // namespace finwing
