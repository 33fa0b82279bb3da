#include "runner/analytic/group_dynamics.h"

namespace finwing::analytic {

PartitionedInverse Partition(const MatX& mass) {
  const int s = static_cast<int>(mass.rows()) - 3;
  const MatX mr = mass.topLeftCorner(3, 3);
  const MatX mrs = mass.topRightCorner(3, s);
  const MatX ms = mass.bottomRightCorner(s, s);
  const Eigen::LDLT<MatX> mr_ldlt(mr);
  const MatX mr_inv_mrs = mr_ldlt.solve(mrs);  // M_r^-1 M_rs
  PartitionedInverse p;
  p.schur = ms - mrs.transpose() * mr_inv_mrs;
  const Eigen::LDLT<MatX> schur_ldlt(p.schur);
  p.m22 = schur_ldlt.solve(MatX::Identity(s, s));
  p.m12 = -mr_inv_mrs * p.m22;
  p.m11 = mr_ldlt.solve(MatX::Identity(3, 3)) - p.m12 * mr_inv_mrs.transpose();
  return p;
}

GroupAcceleration SolveGroup(const MatX& mass, const VecX& c_minus_f,
                             const VecX& sddot) {
  const int s = static_cast<int>(mass.rows()) - 3;
  const PartitionedInverse p = Partition(mass);
  const VecX br = c_minus_f.head(3);
  const VecX bs = c_minus_f.tail(s);
  // [(M_12^-1)^T, M_22^-1] b: the shape rows of M^-1 b.
  const VecX shape_rows = p.m12.transpose() * br + p.m22 * bs;
  GroupAcceleration out;
  out.torques = p.schur * shape_rows + p.schur * sddot;
  const MatX g = p.m12 * p.schur;
  const VecX f = -(p.m11 * br + p.m12 * bs) + g * shape_rows;
  out.rddot = f + g * sddot;
  return out;
}

}  // namespace finwing::analytic
