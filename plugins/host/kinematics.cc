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

void ApplyWrench(const mjModel* m, const mjData* d, int body,
                 const Eigen::Vector3d& force_W,
                 const Eigen::Vector3d& torque_W, const Eigen::Vector3d& p_W,
                 mjtNum* qfrc) {
  // cdof is [angular; linear at subtree_com of the root]: the dof's power
  // is its angular part times the moment about that point plus its linear
  // part times the force.
  const mjtNum* c = d->subtree_com + 3 * m->body_rootid[body];
  const Eigen::Vector3d r = p_W - Eigen::Vector3d(c[0], c[1], c[2]);
  const Eigen::Vector3d moment = torque_W + r.cross(force_W);
  for (int dof = LastDof(m, body); dof >= 0; dof = m->dof_parentid[dof]) {
    const mjtNum* axis = d->cdof + 6 * dof;
    qfrc[dof] += axis[0] * moment[0] + axis[1] * moment[1] +
                 axis[2] * moment[2] + axis[3] * force_W[0] +
                 axis[4] * force_W[1] + axis[5] * force_W[2];
  }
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
