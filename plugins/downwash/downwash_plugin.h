// Downwash between foils (Sec. 3.2.3.4, 3.2.4.1 steps 1-9). Class name
// "downwash". The foils are listed upstream to downstream (the body is foil
// 0); foil i feels the bound vortices of foils j < i at its quarter-chord
// point (lift and drag, (3.27)-(3.31)) and at its midpoint (added mass,
// (3.11)-(3.13)). Computed in order, foil after foil.
//   <instance name="downwash"><config key="foils" value="body,fin1"/>
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "plugins/foil/foil_plugin.h"
#include "plugins/host/plugin.h"
#include "plugins/laws/downwash.h"

namespace finwing {

class DownwashPlugin : public Plugin {
 public:
  // Foil instance names, upstream first. Required.
  static constexpr const char* kFoils = "foils";
  // C_Gamma per foil (one value for all), [0, inf), default 1; 0 turns the
  // downwash shed by that foil off.
  static constexpr const char* kCGamma = "c_gamma";
  // b of the vortex filament in (3.20) per foil [m], (0, inf]; "inf" gives the
  // 2-D limit (3.21). Default: each foil's span.
  static constexpr const char* kVortexSpan = "vortex_span";
  // Strength: kutta ((3.19)+(3.20), 1/(4 pi), default) | eq331 ((3.31), twice
  // as strong). See docs/physics.md.
  static constexpr const char* kForm = "form";
  // Foils that feel the downwash (a subset of `foils`); default all. The
  // others still shed theirs. Strip-theory blade elements of one wing stand
  // side by side, not one behind the other, so they shed onto a tail but not
  // onto each other.
  static constexpr const char* kReceivers = "receivers";

  void Init(const mjModel* m, Config& config,
            const PluginSet& plugins) override;
  void Link(PluginSet& plugins) override;
  ExclusiveUses Exclusive() const override;
  static std::vector<std::string> Keys() {
    return {kFoils, kCGamma, kVortexSpan, kForm, kReceivers};
  }
  static constexpr unsigned kCapabilities = kPassive;
  unsigned Capabilities() const override { return kCapabilities; }
  int Stage() const override { return 0; }
  void Compute(const mjModel* m, mjData* d, Capability capability) override;
  void Describe(std::ostream& os) const override;

  const std::vector<FoilPlugin*>& foils() const { return foils_; }
  laws::DownwashForm form() const { return form_; }

 private:
  std::vector<std::string> names_;
  std::vector<double> c_gamma_;
  std::vector<double> vortex_span_;
  bool span_given_ = false;
  laws::DownwashForm form_ = laws::DownwashForm::kKuttaBiotSavart;
  std::vector<std::string> receiver_names_;
  std::vector<FoilPlugin*> foils_;
  // Flags per foil, as char: std::vector<bool>'s bit access costs in the step.
  std::vector<char> receives_;
  std::vector<char> sheds_;  // some receiver comes after this foil
  std::vector<Eigen::Vector3d> gamma_;
  std::string where_;
  const PluginSet* plugins_ = nullptr;
};

}  // namespace finwing
