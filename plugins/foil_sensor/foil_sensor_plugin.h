// The fluid's load on one foil as MuJoCo sensor values: lift, drag, the
// added-mass force, their couple, the downwash and the power given to the
// fluid (docs/plugins.md, finwing.foil_sensor). MuJoCo plugin
// "finwing.foil_sensor", computed after the acceleration stage:
//   <instance name="fin1_forces"><config key="foil" value="fin1"/></instance>
//   <sensor><plugin name="fin1_forces" plugin="finwing.foil_sensor"
//     instance="fin1_forces"/></sensor>
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "plugins/host/plugin.h"

namespace finwing {

class AddedMassPlugin;
class FoilPlugin;

class FoilSensorPlugin : public Plugin {
 public:
  static constexpr const char* kFoil = "foil";  // finwing.foil instance, req.

  // The sensor's values, world frame: offsets into its sensordata.
  static constexpr int kLift = 0;            // f_L (3.15) [N]
  static constexpr int kDrag = 3;            // f_D (3.16) [N]
  static constexpr int kAddedMassForce = 6;  // f_A (3.10) at the midpoint [N]
  static constexpr int kCouple = 9;          // tau_d (3.49) + tau_A [N m]
  static constexpr int kDownwash = 12;  // w at the quarter chord (3.20) [m/s]
  static constexpr int kPower = 15;     // P given to the fluid [W]
  static constexpr int kDim = 16;
  // "lift_x", ..., "power": the values' names, in their order.
  static const std::array<const char*, kDim>& ValueNames();

  void Init(const mjModel* m, Config& config,
            const PluginSet& plugins) override;
  void Link(PluginSet& plugins) override;
  static std::vector<std::string> Keys() { return {kFoil}; }
  static constexpr unsigned kCapabilities = kSensor;
  unsigned Capabilities() const override { return kCapabilities; }
  // Writes Values() into the sensordata of the instance's plugin sensors.
  void Compute(const mjModel* m, mjData* d, Capability capability) override;
  void Describe(std::ostream& os) const override;

  // The kDim values from the foil's and the added mass's state of the last
  // evaluation and d->qacc; valid after the acceleration stage.
  void Values(const mjData* d, mjtNum* out) const;
  const FoilPlugin& foil() const { return *foil_; }

 private:
  std::string foil_name_;
  std::string where_;
  std::vector<int> sensor_adr_;  // the instance's sensors in sensordata
  const FoilPlugin* foil_ = nullptr;
  // The added-mass instances that hold the foil, with its index in each.
  std::vector<std::pair<const AddedMassPlugin*, size_t>> added_mass_;
};

}  // namespace finwing
