// The wrenches finwing's passive plugins apply to bodies in one evaluation,
// summed per body and mapped to joint space once, J^T w, instead of one
// mj_applyFT per force. Each body's wrench is kept about the centre of mass
// of its tree (MuJoCo's com frame, subtree_com of the root body), where the
// wrenches of a subtree simply add; a dof's generalized force is then its
// com-based axis cdof dotted with the wrench on the subtree it moves.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <vector>

namespace finwing {

class BodyWrenches {
 public:
  // Sized for m and cleared.
  void Reset(const mjModel* m);
  // The force force_W at the point p_W of `body`, plus the couple torque_W.
  // Needs the positions computed (mj_comPos).
  void Add(const mjModel* m, const mjData* d, int body,
           const Eigen::Vector3d& force_W, const Eigen::Vector3d& torque_W,
           const Eigen::Vector3d& p_W);
  // Adds J^T w of every body to qfrc, then clears.
  void ApplyTo(const mjModel* m, const mjData* d, mjtNum* qfrc);

 private:
  std::vector<mjtNum> wrench_;  // per body: [moment about the com; force]
};

}  // namespace finwing
