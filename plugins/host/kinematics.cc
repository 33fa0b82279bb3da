#include "plugins/host/kinematics.h"

#include <vector>

namespace finwing {
namespace {

int LastDof(const mjModel* m, int body) {
  while (body > 0 && m->body_dofnum[body] == 0) body = m->body_parentid[body];
  if (body <= 0) return -1;
  return m->body_dofadr[body] + m->body_dofnum[body] - 1;
}

}  // namespace

std::vector<int> DofChain(const mjModel* m, int body) {
  std::vector<int> chain;
  for (int dof = LastDof(m, body); dof >= 0; dof = m->dof_parentid[dof]) {
    chain.push_back(dof);
  }
  return chain;
}

void PointVelocity(const mjModel* m, const mjData* d, int body,
                   const Eigen::Vector3d& p_W, Eigen::Vector3d* v_W,
                   Eigen::Vector3d* omega_W) {
  // cvel is [angular; linear at subtree_com of the root].
  const mjtNum* cvel = d->cvel + 6 * body;
  const mjtNum* c = d->subtree_com + 3 * m->body_rootid[body];
  const Eigen::Vector3d w(cvel[0], cvel[1], cvel[2]);
  const Eigen::Vector3d v_c(cvel[3], cvel[4], cvel[5]);
  const Eigen::Vector3d r = p_W - Eigen::Vector3d(c[0], c[1], c[2]);
  *omega_W = w;
  *v_W = v_c + w.cross(r);
}

}  // namespace finwing
