// The prescribed-shape reduction of Sec. 3.2.5-3.2.6: with the shape
// accelerations sddot given (3.54), the joint torques follow from (3.55) and
// the group accelerations from the control-affine form (3.56)-(3.59), the
// blocks of M^-1 taken from the partitioned inverse (3.60)-(3.62).
#pragma once

#include "runner/analytic/chain.h"

namespace finwing::analytic {

// The blocks of M^-1 (3.61) and the Schur complement (3.62).
struct PartitionedInverse {
  MatX m11;    // M_11^-1 (3 x 3)
  MatX m12;    // M_12^-1 (3 x 2L)
  MatX m22;    // M_22^-1 (2L x 2L)
  MatX schur;  // (M_22^-1)^-1 = M_s - M_rs^T M_r^-1 M_rs
};

// (3.60)-(3.62) from M = [M_r M_rs; M_rs^T M_s] (added mass included): only
// the 3 x 3 block M_r and the Schur complement are factored.
PartitionedInverse Partition(const MatX& mass);

struct GroupAcceleration {
  Eigen::Vector3d rddot = Eigen::Vector3d::Zero();  // (3.59)
  VecX torques;  // u~ of (3.55), the joint torques on phi_1..phi_2L [N m]
};

// With b = C(q, qdot) - F_Hydro:
//   u~    = (M_22^-1)^-1 [(M_12^-1)^T, M_22^-1] b + (M_22^-1)^-1 sddot  (3.55)
//   f     = -[M_11^-1, M_12^-1] b
//           + M_12^-1 (M_22^-1)^-1 [(M_12^-1)^T, M_22^-1] b          (3.57)
//   g_i   = columns of M_12^-1 (M_22^-1)^-1                          (3.58)
//   rddot = f + sum_i g_i sddot_i                                     (3.59)
GroupAcceleration SolveGroup(const MatX& mass, const VecX& c_minus_f,
                             const VecX& sddot);

}  // namespace finwing::analytic
