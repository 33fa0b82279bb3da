// Quasi-steady foil (Sec. 3.2.3): lift (3.15), drag (3.16) at the
// quarter-chord point and rotational damping (3.2.3.3, (3.49)), written into
// qfrc_passive. MuJoCo plugin "finwing.foil": one instance per foil:
//   <instance name="fin1"><config key="site" value="fin1_qc"/>
//     <config key="chord" value="0.1"/> ...</instance>
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>
#include <cstdint>
#include <string>

#include "plugins/host/plugin.h"
#include "plugins/laws/foil_laws.h"

namespace finwing {

class FoilPlugin : public Plugin {
 public:
  // Configuration keys.
  // Site at the quarter-chord point; its x axis is the chord axis b1 (trailing
  // edge -> leading edge), y the normal b2, z the span axis. Required.
  static constexpr const char* kSite = "site";
  static constexpr const char* kChord = "chord";  // l [m], (0, inf), required
  static constexpr const char* kSpan = "span";    // b [m], (0, inf), 1
  // Force law: allen (3.15)-(3.16) | flat_plate | dickinson. Default allen.
  static constexpr const char* kLaw = "law";
  // C_L [-], [0, 100]: (3.15) for allen, C_La for flat_plate. Required for
  // allen and flat_plate.
  static constexpr const char* kCl = "cl";
  // C_D [-], [0, 100]: (3.16) for allen, sin^2 coefficient for flat_plate.
  // Required for allen and flat_plate.
  static constexpr const char* kCd = "cd";
  static constexpr const char* kCd0 = "cd0";  // C_D0 [-], flat_plate, 0
  // C_D,linear of (3.16) [m/s], [0, inf), default 0.
  static constexpr const char* kCdLinear = "cd_linear";
  // b_d [N m s/rad], [0, inf), default 0: moment -b_d omega about the span
  // axis, omega the body's absolute angular velocity (3.49). Not scaled by
  // the span.
  static constexpr const char* kBd = "bd";

  // What the foil last computed (world frame), for rendering and analysis.
  struct State {
    Eigen::Vector3d p_qc = Eigen::Vector3d::Zero();   // quarter-chord point
    Eigen::Vector3d p_mid = Eigen::Vector3d::Zero();  // midpoint (added mass)
    Eigen::Vector3d b1 = Eigen::Vector3d::UnitX();    // chord axis
    Eigen::Vector3d b2 = Eigen::Vector3d::UnitY();    // normal
    Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();    // span axis
    Eigen::Vector3d v_qc = Eigen::Vector3d::Zero();
    Eigen::Vector3d v_mid = Eigen::Vector3d::Zero();
    Eigen::Vector3d omega = Eigen::Vector3d::Zero();
    Eigen::Vector3d downwash_qc = Eigen::Vector3d::Zero();
    Eigen::Vector3d downwash_mid = Eigen::Vector3d::Zero();
    Eigen::Vector3d flow_qc = Eigen::Vector3d::Zero();   // v_inf + downwash
    Eigen::Vector3d flow_mid = Eigen::Vector3d::Zero();  // (3.12)
    Eigen::Vector3d v_rel = Eigen::Vector3d::Zero();     // (3.24)/(3.28)
    Eigen::Vector3d lift = Eigen::Vector3d::Zero();      // [N]
    Eigen::Vector3d drag = Eigen::Vector3d::Zero();      // [N]
    Eigen::Vector3d damping_moment = Eigen::Vector3d::Zero();  // [N m]
    // The angle of attack [rad] of the last forces (the law needs it only
    // for the flat-plate and Dickinson coefficients).
    double alpha() const { return laws::AngleOfAttack(v_rel, b1, e3); }
  };

  void Init(const mjModel* m, Config& config,
            const PluginSet& plugins) override;
  static std::vector<std::string> Keys() {
    return {kSite, kChord, kSpan, kLaw, kCl, kCd, kCd0, kCdLinear, kBd};
  }
  static constexpr unsigned kCapabilities = kPassive;
  unsigned Capabilities() const override { return kCapabilities; }
  ExclusiveUses Exclusive() const override;
  int Stage() const override { return 1; }
  void Reset() override;
  void Compute(const mjModel* m, mjData* d, Capability capability) override;
  void Describe(std::ostream& os) const override;
  // The flow's component across the chord, (v_rel x b1).e3 (a kink of
  // (3.16)'s |v_rel x b1|), and for the dickinson law also along it, v_rel.b1
  // (its kinks at 90 deg).
  void AppendSwitchingValues(std::vector<double>* out) const override;

  // Reads the frame of the site (positions only); valid after mj_kinematics.
  void UpdateFrame(const mjModel* m, const mjData* d);
  // Reads frame and velocities once per passive evaluation `evaluation`.
  void UpdateKinematics(const mjModel* m, const mjData* d, uint64_t evaluation);
  // Sets the downwash at the quarter-chord point and at the midpoint for this
  // evaluation and the resulting relative flow.
  void SetDownwash(const Eigen::Vector3d& w_qc, const Eigen::Vector3d& w_mid);
  // Bound circulation (3.19) in the current relative flow.
  Eigen::Vector3d Circulation() const;

  const State& state() const { return state_; }
  const laws::FoilSection& section() const { return section_; }
  int body() const { return body_; }
  int site() const { return site_; }
  double bd() const { return bd_; }

 private:
  laws::FoilSection section_;
  double bd_ = 0;
  int site_ = -1;
  int body_ = -1;
  std::string site_name_;
  Eigen::Vector3d v_inf_ = Eigen::Vector3d::Zero();  // of this evaluation
  const PluginSet* plugins_ = nullptr;
  uint64_t kinematics_evaluation_ = 0;
  State state_;
};

}  // namespace finwing
