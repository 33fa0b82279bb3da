#include "plugins/host/accelerations.h"

#include <cstdint>
#include <cstring>

#include "plugins/host/plugin_set.h"
#include "plugins/laws/prescribed_motion.h"

namespace finwing {

AccelerationSolver::AccelerationSolver(const mjModel* m,
                                       const PluginSet& plugins)
    : plugins_(&plugins) {
  size_t servo_actuators = 0;
  for (const auto& p : plugins.instances()) {
    if (auto* a = dynamic_cast<AccelerationForce*>(p.get())) {
      added_mass_.push_back(a);
    }
    if (auto* s = dynamic_cast<PrescribedDofs*>(p.get())) {
      prescribed_.push_back(s);
      dofs_.insert(dofs_.end(), s->dofs().begin(), s->dofs().end());
      servo_actuators += s->actuators().size();
    }
  }
  other_actuators_ = static_cast<size_t>(m->nu) > servo_actuators;
  const int nv = static_cast<int>(m->nv);
  free_ = laws::OtherDofs(nv, dofs_);
  bias_.resize(nv);
  h_ = Eigen::MatrixXd::Zero(nv, nv);
  added_.resize(nv, nv);
  // MuJoCo's M is sparse, rows of (column, value); the lower triangle's
  // entries, mirrored, are the dense matrix.
  for (int i = 0; i < nv; ++i) {
    const int adr = m->M_rowadr[i];
    for (int k = adr; k < adr + m->M_rownnz[i]; ++k) {
      const int j = m->M_colind[k];
      const MassEntry entry{k, static_cast<size_t>(i), static_cast<size_t>(j)};
      if (j == i) mass_diagonal_.push_back(entry);
      if (j < i) mass_lower_.push_back(entry);
    }
  }
  f_.resize(nv);
  a_cmd_.resize(static_cast<Eigen::Index>(dofs_.size()));
  motion_.qacc = Eigen::VectorXd::Zero(nv);
}

const Eigen::MatrixXd& AccelerationSolver::AddedMassMatrix(const mjModel* m,
                                                           const mjData* d) {
  added_.setZero();
  for (AccelerationForce* a : added_mass_) a->AddMassMatrix(m, d, &added_);
  return added_;
}

bool AccelerationSolver::AnyAppliedWrench(const mjModel* m, const mjData* d) {
  // OR the bit patterns: a -0.0 counts as applied, which is harmless.
  const auto n = 6 * static_cast<size_t>(m->nbody);
  uint64_t bits = 0;
  for (size_t i = 6; i < n; ++i) {
    uint64_t word;
    std::memcpy(&word, d->xfrc_applied + i, sizeof(word));
    bits |= word;
  }
  return bits != 0;
}

void AccelerationSolver::SmoothForce(const mjModel* m, mjData* d) {
  const int nv = static_cast<int>(m->nv);
  const mjtNum* bias = d->qfrc_bias;
  if (!InActuationStage(m)) {
    // The passive stage comes before MuJoCo's qfrc_bias: compute it here.
    mj_rne(m, d, 0, bias_.data());
    bias = bias_.data();
  }
  for (int i = 0; i < nv; ++i) {
    f_[i] = d->qfrc_passive[i] - bias[i] + d->qfrc_applied[i];
  }
  if (AnyAppliedWrench(m, d)) {
    for (int b = 1; b < static_cast<int>(m->nbody); ++b) {
      const mjtNum* w = d->xfrc_applied + 6 * b;
      mj_applyFT(m, d, w, w + 3, d->xipos + 3 * b, b, f_.data());
    }
  }
  if (other_actuators_) {
    // The other actuators' forces, from MuJoCo's own actuation stage; the
    // servo writes none meanwhile.
    auto* set = const_cast<PluginSet*>(plugins_);
    set->set_measuring_other_actuators(true);
    mj_fwdActuation(m, d);
    set->set_measuring_other_actuators(false);
    for (int i = 0; i < nv; ++i) f_[i] += d->qfrc_actuator[i];
  }
}

void AccelerationSolver::Command(const mjModel* m, const mjData* d) {
  Eigen::Index offset = 0;
  for (PrescribedDofs* s : prescribed_) {
    s->CommandedAccelerations(m, d, &servo_a_cmd_);
    a_cmd_.segment(offset, servo_a_cmd_.size()) = servo_a_cmd_;
    offset += servo_a_cmd_.size();
  }
}

void AccelerationSolver::Solve(const mjModel* m, mjData* d) {
  if (!active()) return;
  const int nv = static_cast<int>(m->nv);
  passive_ = Eigen::Map<const Eigen::VectorXd>(d->qfrc_passive, nv);
  SmoothForce(m, d);
  // H = M + A, from MuJoCo's sparse M (the hooked stepper has put the added
  // mass in it). A may fill entries that M's pattern leaves out: MuJoCo
  // drops the couplings of "simple" dofs, such as two slides in one body.
  const auto nv_size = static_cast<size_t>(nv);
  h_.setZero();
  double* h = h_.data();
  for (const MassEntry& e : mass_diagonal_) {
    h[e.row * nv_size + e.row] = d->M[e.sparse];
  }
  for (const MassEntry& e : mass_lower_) {
    h[e.row * nv_size + e.col] = h[e.col * nv_size + e.row] = d->M[e.sparse];
  }
  const bool correct = !plugins_->hooked() && has_added_mass();
  if (correct) {
    for (AccelerationForce* a : added_mass_) a->AddMassMatrix(m, d, &h_);
  }
  laws::SolvePrescribedMotion(h_, f_, dofs_, free_, a_cmd_, &motion_);
  Eigen::Index offset = 0;
  for (PrescribedDofs* s : prescribed_) {
    const auto n = static_cast<Eigen::Index>(s->dofs().size());
    s->SetForces(motion_.tau.segment(offset, n));
    offset += n;
  }
  if (correct) {
    AddReaction(d, d->qfrc_passive);
    WarnOnceIfConstrained(m, d);
  }
}

void AccelerationSolver::AddReaction(const mjData* d,
                                     mjtNum* qfrc_passive) const {
  // (M + A) a* = f + E_P tau, so -A a* = M a* - f - E_P tau: one product
  // with MuJoCo's sparse M instead of one per added-mass plugin.
  const double* a_star = motion_.qacc.data();
  for (Eigen::Index i = 0; i < f_.size(); ++i) qfrc_passive[i] -= f_[i];
  for (const MassEntry& e : mass_diagonal_) {
    qfrc_passive[e.row] += d->M[e.sparse] * a_star[e.row];
  }
  for (const MassEntry& e : mass_lower_) {
    const double m_ij = d->M[e.sparse];
    qfrc_passive[e.row] += m_ij * a_star[e.col];
    qfrc_passive[e.col] += m_ij * a_star[e.row];
  }
  for (size_t k = 0; k < dofs_.size(); ++k) {
    qfrc_passive[dofs_[k]] -= motion_.tau[static_cast<Eigen::Index>(k)];
  }
}

void AccelerationSolver::WarnOnceIfConstrained(const mjModel* /*m*/,
                                               const mjData* d) {
  if (warned_ || d->nefc == 0) return;
  warned_ = true;
  mju_warning(
      "finwing: %s: %d constraint rows are active (contacts, joint limits or "
      "equalities) in a model with added mass. MuJoCo's constraint solver "
      "sees its rigid-body mass matrix without the added mass, so the "
      "constraint forces and the constrained motion are those of a body "
      "without the fluid's inertia; the unconstrained motion stays exact. "
      "finwing's hooked stepper (finwing::Simulation, Stepper::kHooked) "
      "includes the "
      "added mass in the constraint solve.",
      plugins_->source().c_str(), static_cast<int>(d->nefc));
}

}  // namespace finwing
