// Words for a run that went wrong: which joint a dof or a qpos entry belongs
// to, and what each MuJoCo warning (mjData.warning) means with its likely
// cause. Simulation's checks build their messages from these.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace finwing {

// "joint 'NAME' (body 'BODY')" for the joint owning dof `dof`; unnamed joints
// and bodies are given by number.
std::string DescribeDof(const mjModel* m, int dof);
// The same for the joint whose position coordinates hold qpos[`index`].
std::string DescribeQpos(const mjModel* m, int index);
// What MuJoCo's warning `warning` (an mjtWarning) with its `info` (the
// lastinfo of mjData.warning) means, and the likely cause, as one sentence.
std::string DescribeWarning(const mjModel* m, int warning, int info);

}  // namespace finwing
