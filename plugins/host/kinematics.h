// Point kinematics read from mjData (world frame).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <vector>

namespace finwing {

// Velocity of the body-fixed point p_W and the body's angular velocity.
void PointVelocity(const mjModel* m, const mjData* d, int body,
                   const Eigen::Vector3d& p_W, Eigen::Vector3d* v_W,
                   Eigen::Vector3d* omega_W);

// The dofs that move `body`: its own and its ancestors', from the body's last
// dof to the root (each entry's parent dof follows it).
std::vector<int> DofChain(const mjModel* m, int body);

}  // namespace finwing
