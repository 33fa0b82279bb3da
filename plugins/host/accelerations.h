// The accelerations of a model with added mass or a gait servo, made right
// under plain mj_step. MuJoCo solves M qacc = qfrc_smooth with its own mass
// matrix M, which no plugin can change. After finwing's passive forces this
// solver finds the accelerations a* of the full equations
//   (M + A) a* = f + E_P tau,   a*_P = a_cmd,
// where A is the added mass in joint coordinates, f every other smooth force
// (passive, -bias, applied, the other actuators) and tau the servo's forces
// on its dofs P; it then adds -A a* to qfrc_passive and hands tau to the
// servo's actuators. MuJoCo's own qacc = M^-1 (f - A a* + E_P tau) is then a*
// exactly, at any mass ratio and with no lag (docs/physics.md, "The
// acceleration part: exact under plain mj_step").
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <vector>

#include "plugins/host/plugin.h"
#include "plugins/laws/prescribed_motion.h"

namespace finwing {

class AccelerationSolver {
 public:
  AccelerationSolver(const mjModel* m, const PluginSet& plugins);

  bool active() const { return !added_mass_.empty() || !prescribed_.empty(); }
  bool has_added_mass() const { return !added_mass_.empty(); }
  // The servos' commanded accelerations, from the time, qpos and qvel. Runs
  // at the start of the passive stage, so that their sines are computed
  // while the foils are, not on the way to the solve.
  void Command(const mjModel* m, const mjData* d);
  // Runs at the end of the passive stage (PluginSet::ComputePassive), or at
  // the start of the actuation stage (InActuationStage), after Command.
  void Solve(const mjModel* m, mjData* d);
  // Whether Solve runs in MuJoCo's actuation stage, where qfrc_bias is
  // known: when the servo's actuators are all the model's actuators, and
  // actuation is on. Otherwise it runs after the passive forces and
  // computes the bias and the other actuators' forces itself.
  bool InActuationStage(const mjModel* m) const {
    return !prescribed_.empty() && !other_actuators_ &&
           !mjDISABLED(mjDSBL_ACTUATION);
  }
  // A(q), the added mass in joint coordinates (nv x nv).
  const Eigen::MatrixXd& AddedMassMatrix(const mjModel* m, const mjData* d);
  // The accelerations of the last Solve.
  const Eigen::VectorXd& qacc() const { return motion_.qacc; }
  // qfrc_passive of the last Solve before it added -A a*: every passive
  // force at zero acceleration (the added mass's velocity part included).
  const Eigen::VectorXd& passive_without_acceleration() const {
    return passive_;
  }

 private:
  void SmoothForce(const mjModel* m, mjData* d);
  // Whether any body has an xfrc_applied: one branch for the usual all-zero
  // case (mju_isZero's early exit costs more on this hot path).
  static bool AnyAppliedWrench(const mjModel* m, const mjData* d);
  // Adds -A a* to qfrc_passive.
  void AddReaction(const mjData* d, mjtNum* qfrc_passive) const;
  void WarnOnceIfConstrained(const mjModel* m, const mjData* d);

  const PluginSet* plugins_;
  std::vector<AccelerationForce*> added_mass_;
  std::vector<PrescribedDofs*> prescribed_;
  std::vector<int> dofs_;         // every prescribed dof, in order
  std::vector<int> free_;         // the others
  bool other_actuators_ = false;  // actuators that no servo drives
  bool warned_ = false;
  std::vector<mjtNum> bias_;
  struct MassEntry {
    int sparse;       // in MuJoCo's d->M
    size_t row, col;  // row >= col
  };
  std::vector<MassEntry> mass_diagonal_, mass_lower_;
  Eigen::MatrixXd h_, added_;  // M + A (dense), A
  Eigen::VectorXd f_, a_cmd_, servo_a_cmd_, passive_;
  laws::PrescribedMotion motion_;
};

}  // namespace finwing
