// Vibrational control (Sec. 2.5, (2.16)): state feedback plus high-frequency,
// high-amplitude periodic inputs on chosen joints,
//   u_k = bias_k - kp_k (q_k - target_k) - kd_k qd_k + omega v_k(omega t),
// with v_k the zero-mean, T-periodic input waveforms of Ch. 2
// (plugins/gait/input_waveforms.h) and omega = 1/epsilon of Theorem 1.8.
// For the two-link mechanism on a cart, joints=cart,link1 with kp = k_pc,
// k_p1, kd = k_dc, 0, target = x_d, theta_d1 and bias = 0, tau_s. It is an
// actuator plugin: the forces are those of its actuators. MuJoCo plugin
// "finwing.vibration":
//   <instance name="inputs"><config key="kp" value="5,10"/> ...
//   <actuator><plugin joint="cart" instance="inputs"/>
//             <plugin joint="link1" instance="inputs"/>
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "plugins/gait/input_waveforms.h"
#include "plugins/host/actuated_joints.h"
#include "plugins/host/plugin.h"

namespace finwing {

class VibrationPlugin : public Plugin {
 public:
  // The input joints (hinge or slide) are those of the instance's plugin
  // actuators, in the order of <actuator>.
  // Feedback gains per joint: kp [N/m or N m/rad], kd [N s/m or N m s/rad],
  // [0, inf), default 0.
  static constexpr const char* kKp = "kp";
  static constexpr const char* kKd = "kd";
  // Feedback target per joint [m or rad], default 0.
  static constexpr const char* kTarget = "target";
  // Constant force per joint (tau_s of (2.16)) [N or N m], default 0.
  static constexpr const char* kBias = "bias";
  // omega [1/s] of u = omega v(omega t), (0, inf). Required.
  static constexpr const char* kOmega = "omega";
  // The input-waveform keys (shape, v_period, b, phi, ...) follow.

  // Every key, for up to kMaxJoints joints.
  static constexpr size_t kMaxJoints = 16;
  static std::vector<std::string> Keys();
  static constexpr unsigned kCapabilities = kActuator;

  void Init(const mjModel* m, Config& config,
            const PluginSet& plugins) override;
  unsigned Capabilities() const override { return kCapabilities; }
  // Writes the forces into actuator_force.
  void Compute(const mjModel* m, mjData* d, Capability capability) override;
  void Describe(std::ostream& os) const override;
  void CopySettingsFrom(const Plugin& other) override;

  // Replace the waveforms and omega: `overrides` (key=value) are merged over
  // the model's waveform keys and parsed strictly; `where` names their
  // origin in messages. Throws ConfigError.
  void SetInputs(const std::map<std::string, std::string>& overrides,
                 const std::string& where);
  // Off: only the feedback acts (the drift of Y_0 in (1.9)).
  void set_vibration_enabled(bool on) { vibration_on_ = on; }
  bool vibration_enabled() const { return vibration_on_; }

  const std::vector<ActuatedJoint>& joints() const { return joints_; }
  const gait::InputWaveforms& inputs() const { return inputs_; }
  double omega() const { return omega_; }
  // Times t in [0, T / omega) where a vibrational input jumps (square
  // waves): the breakpoints of v_k at omega t.
  std::vector<double> Breakpoints() const;
  // The period of the vibrational inputs, T / omega [s].
  double period() const { return inputs_.period / omega_; }
  // The vibrational part omega v_k(omega t) at time t.
  std::vector<double> VibrationalForces(double t) const;
  // Everything of the last evaluation, per joint [N or N m].
  const std::vector<double>& forces() const { return forces_; }

 private:
  void Rebuild();
  std::vector<ActuatedJoint> joints_;
  std::vector<double> kp_, kd_, target_, bias_;
  double omega_ = 0;
  gait::InputWaveforms inputs_;
  std::map<std::string, std::string> input_keys_;
  std::vector<std::unique_ptr<gait::Waveform>> waveforms_;
  std::vector<double> forces_;
  bool vibration_on_ = true;
};

}  // namespace finwing
