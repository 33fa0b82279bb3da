// The stages of MuJoCo's pipeline that a model can never need, decided from
// the mjModel alone. Simulation switches them off (mjOption.disableflags)
// when it loads a model: a step then does less work and gives the same
// numbers to the last bit.
//   mjDSBL_CONSTRAINT: no equality constraint, no joint or tendon limit, no
//     friction loss, no flex, and no contact possible (no <pair>, and no two
//     geoms whose contype and conaffinity match). Skips collision detection,
//     the constraint rows and the solver.
//   mjDSBL_DAMPER: no joint, tendon or actuator damping and no actuator
//     armature (which would make MuJoCo's Euler integrate implicitly).
//   mjDSBL_SPRING: no joint or tendon stiffness; only when the dampers are
//     needed. MuJoCo skips every passive force, finwing's plugins among them,
//     when both are off, so finwing never switches off both.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace finwing {

// The mjtDisableBit flags that `m` can do without and does not set itself.
int UnneededStages(const mjModel* m);

// The flags' names as in MJCF's <flag>: "constraint, damper"; "none" for 0.
std::string StageNames(int flags);

// Whether MuJoCo runs its passive stage, where finwing's plugins compute
// their forces and the accelerations: not with spring and damper both
// disabled by the model's <flag>.
inline bool RunsPassiveStage(const mjModel* m) {
  constexpr int kBoth = mjDSBL_SPRING | mjDSBL_DAMPER;
  return (m->opt.disableflags & kBoth) != kBoth;
}
// Why finwing's plugins cannot run on such a model, naming `source`.
std::string NoPassiveStageMessage(const std::string& source);

}  // namespace finwing
