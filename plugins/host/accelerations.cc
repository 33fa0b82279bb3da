#include "plugins/host/accelerations.h"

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
  mass_.resize(nv, nv);
  added_.resize(nv, nv);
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

bool AccelerationSolver::InActuationStage(const mjModel* m) const {
  return !prescribed_.empty() && !other_actuators_ &&
         !mjDISABLED(mjDSBL_ACTUATION);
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
  for (int b = 1; b < static_cast<int>(m->nbody); ++b) {
    const mjtNum* w = d->xfrc_applied + 6 * b;
    if (w[0] || w[1] || w[2] || w[3] || w[4] || w[5]) {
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

void AccelerationSolver::Solve(const mjModel* m, mjData* d) {
  if (!active()) return;
  const int nv = static_cast<int>(m->nv);
  passive_ = Eigen::Map<const Eigen::VectorXd>(d->qfrc_passive, nv);
  SmoothForce(m, d);
  Eigen::Index offset = 0;
  for (PrescribedDofs* s : prescribed_) {
    s->CommandedAccelerations(m, d, &servo_a_cmd_);
    a_cmd_.segment(offset, servo_a_cmd_.size()) = servo_a_cmd_;
    offset += servo_a_cmd_.size();
  }
  // MuJoCo's mass matrix; the hooked stepper has put the added mass in it.
  mj_fullM(m, d, mass_.data());  // symmetric: row or column major alike
  const bool correct = !plugins_->hooked() && has_added_mass();
  if (correct) {
    for (AccelerationForce* a : added_mass_) a->AddMassMatrix(m, d, &mass_);
  }
  laws::SolvePrescribedMotion(mass_, f_, dofs_, free_, a_cmd_, &motion_);
  offset = 0;
  for (PrescribedDofs* s : prescribed_) {
    const auto n = static_cast<Eigen::Index>(s->dofs().size());
    s->SetForces(motion_.tau.segment(offset, n));
    offset += n;
  }
  if (correct) {
    for (AccelerationForce* a : added_mass_) {
      a->SubtractReaction(motion_.qacc, d->qfrc_passive);
    }
    WarnOnceIfConstrained(m, d);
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
