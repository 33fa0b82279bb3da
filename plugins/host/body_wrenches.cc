#include "plugins/host/body_wrenches.h"

namespace finwing {

void BodyWrenches::Reset(const mjModel* m) {
  wrench_.assign(6 * static_cast<size_t>(m->nbody), 0.0);
}

void BodyWrenches::Add(const mjModel* m, const mjData* d, int body,
                       const Eigen::Vector3d& force_W,
                       const Eigen::Vector3d& torque_W,
                       const Eigen::Vector3d& p_W) {
  const mjtNum* c = d->subtree_com + 3 * m->body_rootid[body];
  const Eigen::Vector3d r = p_W - Eigen::Vector3d(c[0], c[1], c[2]);
  const Eigen::Vector3d moment = torque_W + r.cross(force_W);
  mjtNum* w = wrench_.data() + 6 * static_cast<size_t>(body);
  for (int k = 0; k < 3; ++k) {
    w[k] += moment[k];
    w[3 + k] += force_W[k];
  }
}

void BodyWrenches::ApplyTo(const mjModel* m, const mjData* d, mjtNum* qfrc) {
  // Bodies come after their parents: from the leaves up, each body's wrench
  // is its subtree's when its dofs read it.
  for (int b = m->nbody - 1; b > 0; --b) {
    mjtNum* w = wrench_.data() + 6 * static_cast<size_t>(b);
    const int first = m->body_dofadr[b];
    for (int dof = first; dof < first + m->body_dofnum[b]; ++dof) {
      const mjtNum* axis = d->cdof + 6 * dof;
      qfrc[dof] += axis[0] * w[0] + axis[1] * w[1] + axis[2] * w[2] +
                   axis[3] * w[3] + axis[4] * w[4] + axis[5] * w[5];
    }
    const int parent = m->body_parentid[b];
    mjtNum* w_parent = wrench_.data() + 6 * static_cast<size_t>(parent);
    for (int k = 0; k < 6; ++k) {
      if (parent != 0) w_parent[k] += w[k];
      w[k] = 0;
    }
  }
}

}  // namespace finwing
