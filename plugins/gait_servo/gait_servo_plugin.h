// The gait servo (Sec. 3.2.5): prescribes chosen joints along periodic paths
// by feedback inversion (3.55). At every evaluation the acceleration solver
// (plugins/host/accelerations.h) finds the joint torques u that give the
// commanded accelerations of the prescribed coordinates P with the current
// mass matrix (added mass included), bias, passive, applied and other
// actuator forces:
//   qacc_P = [M^-1]_PP u + [M^-1 f]_P = a_cmd
//   u = ([M^-1]_PP)^-1 (a_cmd - [M^-1 f]_P),  ([M^-1]_PP)^-1 the Schur
//   complement (3.62),
// with a_cmd = a_path + w^2 (q_path - q) + 2 w (v_path - v): a critically
// damped correction at rate w that holds the shape on its path. The servo is
// an actuator plugin: the torques are the forces of its actuators, so
// MuJoCo's actuator forces and sensors see them. MuJoCo plugin
// "finwing.gait_servo":
//   <plugin plugin="finwing.gait_servo"><instance name="gait">
//     <config key="mapping" value="body_relative"/>
//     <config key="omega_hz" value="15"/> ...
//   <actuator><plugin name="ped1" joint="ped1" instance="gait"/>
//             <plugin name="fin1" joint="fin1" instance="gait"/>
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "plugins/gait/gait.h"
#include "plugins/host/plugin.h"

namespace finwing {

class GaitServoPlugin : public Plugin, public PrescribedDofs {
 public:
  // The prescribed joints (hinge or slide) are those of the instance's plugin
  // actuators, in the order of <actuator>.
  // body_relative: the paths are body-relative angles (3.2)/(3.7) of a chain
  // of peduncle/fin pairs, joint k following phi_k - phi_(k-1); joint: the
  // paths are the joint coordinates themselves. Default joint.
  static constexpr const char* kMapping = "mapping";
  // Correction rate w [1/s], (0, inf). Default 0.02 / timestep. Weak on
  // purpose: it only removes drift (round-off, initial offsets); RK4 already
  // integrates the prescribed accelerations like Simpson's rule, whose error
  // cancels over each period, while a stiff correction feeds the path into
  // the truncation error (docs/physics.md, "Gait servo").
  static constexpr const char* kCorrectionRate = "correction_rate";
  // The gait keys of plugins/gait/gait.h follow.
  static std::vector<std::string> Keys();
  static constexpr unsigned kCapabilities = kActuator;
  // plugin_state holds the number of the live gait: 0 the model's, else a
  // 52-bit hash of the keys of a gait set by SetGait or ReplaceGait in this
  // process. mj_resetData sets 0, mj_getState/mj_setState and mj_copyData
  // carry it.
  static constexpr int kStateSize = 1;

  void Init(const mjModel* m, Config& config,
            const PluginSet& plugins) override;
  unsigned Capabilities() const override { return kCapabilities; }
  // Writes the forces of the last solve into actuator_force.
  void Compute(const mjModel* m, mjData* d, Capability capability) override;
  void Describe(std::ostream& os) const override;
  // Back to the model's gait.
  void Reset() override;

  // PrescribedDofs.
  const std::vector<int>& dofs() const override { return dofs_; }
  const std::vector<int>& actuators() const override { return actuators_; }
  void CommandedAccelerations(const mjModel* m, const mjData* d,
                              Eigen::VectorXd* a_cmd) const override;
  void SetForces(const Eigen::Ref<const Eigen::VectorXd>& tau) override {
    torques_ = tau;
  }

  // Replace the gait of this mjData until mj_resetData; `overrides`
  // (key=value) are merged over the live gait's keys and parsed strictly,
  // `where` naming their origin in messages (e.g. "--gait"). Throws
  // ConfigError.
  void SetGait(const std::map<std::string, std::string>& overrides,
               const std::string& where);
  // The same with exactly the gait keys `keys`, merged over nothing.
  void ReplaceGait(const std::map<std::string, std::string>& keys,
                   const std::string& where);
  // The live gait (the one plugin_state names) and its keys.
  const gait::Gait& gait() const { return Live().gait; }
  const gait::GaitLayout& layout() const { return layout_; }
  const std::map<std::string, std::string>& gait_keys() const {
    return Live().keys;
  }

  // Paths of the prescribed coordinates as configured (body-relative angles
  // for mapping=body_relative), at time t.
  std::vector<gait::PathSample> CoordinatePaths(double t) const;
  // Paths of the joints (mapped to MuJoCo's relative hinges).
  std::vector<gait::PathSample> JointPaths(double t) const;
  // Puts the joints on their paths at time d->time (qpos, qvel).
  void SetStateOnPath(const mjModel* m, mjData* d) const;

  const std::vector<int>& joint_ids() const { return joints_; }
  bool body_relative() const { return body_relative_; }
  double correction_rate() const { return correction_rate_; }
  // Torques of the last evaluation [N m or N], per prescribed joint.
  const Eigen::VectorXd& torques() const { return torques_; }

 private:
  std::vector<std::string> joint_names_;
  std::vector<int> joints_, dofs_, actuators_;
  std::vector<double> gear_;
  bool body_relative_ = false;
  double correction_rate_ = 0;
  gait::GaitLayout layout_;
  struct ParsedGait {
    gait::Gait gait;
    std::map<std::string, std::string> keys;
    std::vector<std::unique_ptr<gait::Waveform>> waveforms;
  };
  // The gaits this instance has parsed, by number (0 the model's).
  mutable std::map<double, ParsedGait> parsed_;
  // The gait numbered `number`, parsed on first use. Throws ConfigError for
  // a number no gait has.
  const ParsedGait& Parsed(double number) const;
  // The gait plugin_state names (the last one set without an mjData).
  const ParsedGait& Live() const;
  // Makes `keys` (strict) the live gait.
  void Activate(const std::map<std::string, std::string>& keys,
                const std::string& where);
  // JointPaths into `p` (resized; no allocation once it has the size).
  void FillJointPaths(double t, std::vector<gait::PathSample>* p) const;

  std::string where_;
  const PluginSet* plugins_ = nullptr;
  double number_ = 0;  // the live gait without an mjData
  mutable const ParsedGait* live_ = nullptr;
  mutable double live_number_ = -1;
  // CommandedAccelerations' paths, of the gait live_number_ at paths_time_.
  mutable std::vector<gait::PathSample> paths_;
  mutable double paths_time_ = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd torques_;
};

}  // namespace finwing
