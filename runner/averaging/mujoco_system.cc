#include "runner/averaging/mujoco_system.h"

#include <cmath>
#include <cstring>
#include <numbers>

#include "plugins/config/config.h"
#include "plugins/host/accelerations.h"

namespace finwing::averaging {

MujocoSystem::MujocoSystem(Simulation& sim,
                           const std::vector<std::string>& inputs)
    : sim_(sim), m_(sim.model()) {
  const std::string& where = sim.source();
  for (int j = 0; j < m_->njnt; ++j) {
    if (m_->jnt_type[j] != mjJNT_HINGE && m_->jnt_type[j] != mjJNT_SLIDE) {
      throw ConfigError(where + ": joint '" + DofName(m_, m_->jnt_dofadr[j]) +
                        "' is a free or ball joint; symmetric products here "
                        "need coordinates q = qpos (hinges and slides only)");
    }
  }
  if (sim.plugins().solver().has_added_mass()) {
    throw ConfigError(where +
                      ": a plugin adds to the mass matrix (added "
                      "mass); symmetric products take the Christoffel terms "
                      "from mj_rne, which knows only the rigid bodies");
  }
  if (inputs.empty()) throw ConfigError(where + ": no input joints given");
  for (const auto& name : inputs) {
    const int j = mj_name2id(m_, mjOBJ_JOINT, name.c_str());
    if (j < 0) {
      throw ConfigError(where + ": input joint '" + name +
                        "' is not a joint of the model");
    }
    for (int d : input_dofs_) {
      if (d == m_->jnt_dofadr[j]) {
        throw ConfigError(where + ": input joint '" + name +
                          "' is listed twice");
      }
    }
    input_dofs_.push_back(m_->jnt_dofadr[j]);
  }
  vibration_ = sim.plugins().All<VibrationPlugin>();
  scratch_ = mj_makeData(m_);
}

MujocoSystem::~MujocoSystem() { mj_deleteData(scratch_); }

std::vector<std::string> MujocoSystem::coordinate_names() const {
  std::vector<std::string> out;
  for (int i = 0; i < m_->nv; ++i) out.push_back(DofName(m_, i));
  return out;
}

Eigen::MatrixXd MujocoSystem::MassMatrix(const Eigen::VectorXd& q) const {
  const int n = m_->nv;
  std::memcpy(scratch_->qpos, q.data(), sizeof(mjtNum) * n);
  mj_kinematics(m_, scratch_);
  mj_comPos(m_, scratch_);
  mj_makeM(m_, scratch_);
  Eigen::Matrix<mjtNum, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> full(
      n, n);
  mj_fullM(m_, scratch_, full.data());
  return full;
}

Eigen::VectorXd MujocoSystem::QuadraticForce(const Eigen::VectorXd& q,
                                             const Eigen::VectorXd& v) const {
  const int n = m_->nv;
  std::memcpy(scratch_->qpos, q.data(), sizeof(mjtNum) * n);
  std::memcpy(scratch_->qvel, v.data(), sizeof(mjtNum) * n);
  mj_kinematics(m_, scratch_);
  mj_comPos(m_, scratch_);
  mj_comVel(m_, scratch_);
  Eigen::VectorXd c(n);
  mj_rne(m_, scratch_, 0, c.data());
  return c;
}

Eigen::VectorXd MujocoSystem::InputForce(int i,
                                         const Eigen::VectorXd& /*q*/) const {
  return Eigen::VectorXd::Unit(m_->nv, input_dofs_[i]);
}

Eigen::VectorXd MujocoSystem::DriftAcceleration(
    const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  mjData* d = sim_.data();
  const int n = m_->nv;
  // Evaluate on the simulation's data (its plugins are attached to it) and
  // put its state back afterwards.
  std::vector<mjtNum> qpos(d->qpos, d->qpos + n), qvel(d->qvel, d->qvel + n);
  const double time = d->time;
  std::vector<bool> was_on;
  for (auto* v : vibration_) {
    was_on.push_back(v->vibration_enabled());
    v->set_vibration_enabled(false);
  }
  std::memcpy(d->qpos, q.data(), sizeof(mjtNum) * n);
  std::memcpy(d->qvel, qd.data(), sizeof(mjtNum) * n);
  sim_.Forward(false);
  Eigen::VectorXd a = Eigen::Map<const Eigen::VectorXd>(d->qacc, n);
  for (size_t k = 0; k < vibration_.size(); ++k) {
    vibration_[k]->set_vibration_enabled(was_on[k]);
  }
  // The state goes back; the derived quantities are recomputed by the next
  // step or forward pass.
  std::memcpy(d->qpos, qpos.data(), sizeof(mjtNum) * n);
  std::memcpy(d->qvel, qvel.data(), sizeof(mjtNum) * n);
  d->time = time;
  return a;
}

Eigen::VectorXd MujocoSystem::DefaultConfiguration() const {
  return Eigen::Map<const Eigen::VectorXd>(m_->qpos0, m_->nq);
}

Eigen::VectorXd MujocoSystem::ParseConfiguration(
    const std::string& text, const std::string& option) const {
  Eigen::VectorXd q = DefaultConfiguration();
  for (const auto& item : SplitList(text)) {
    const auto eq = item.find('=');
    const std::string name = item.substr(0, eq);
    const int j = eq == std::string::npos
                      ? -1
                      : mj_name2id(m_, mjOBJ_JOINT, name.c_str());
    if (j < 0) {
      throw ConfigError(option + ": '" + item +
                        "' is not JOINT=VALUE with a joint of the model "
                        "(VALUE in m or rad, or e.g. 20deg)");
    }
    std::string value = item.substr(eq + 1);
    double scale = 1;
    if (value.size() > 3 && value.compare(value.size() - 3, 3, "deg") == 0) {
      if (m_->jnt_type[j] != mjJNT_HINGE) {
        throw ConfigError(option + ": joint '" + name +
                          "' is a slide; give its value in m");
      }
      value.resize(value.size() - 3);
      scale = std::numbers::pi / 180;
    }
    const auto v = ParseNumber(value, false);
    if (!v) {
      throw ConfigError(option + ": joint '" + name + "': '" +
                        item.substr(eq + 1) + "' is not a finite number");
    }
    q[m_->jnt_qposadr[j]] = *v * scale;
  }
  return q;
}

Eigen::MatrixXd AbsoluteAngleMap(const mjModel* m, const mjData* d,
                                 std::vector<std::string>* names) {
  const int n = m->nv;
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
  if (names) names->clear();
  for (int k = 0; k < n; ++k) {
    const int jk = m->dof_jntid[k];
    if (names) {
      names->push_back(DofName(m, k) +
                       (m->jnt_type[jk] == mjJNT_HINGE ? "_abs" : ""));
    }
    if (m->jnt_type[jk] != mjJNT_HINGE) continue;
    const Eigen::Map<const Eigen::Vector3d> axis(d->xaxis + 3 * jk);
    for (int p = m->dof_parentid[k]; p >= 0; p = m->dof_parentid[p]) {
      const int jp = m->dof_jntid[p];
      if (m->jnt_type[jp] != mjJNT_HINGE) continue;
      const double c =
          axis.dot(Eigen::Map<const Eigen::Vector3d>(d->xaxis + 3 * jp));
      if (std::fabs(std::fabs(c) - 1) < 1e-9) a(k, p) = c > 0 ? 1.0 : -1.0;
    }
  }
  return a;
}

}  // namespace finwing::averaging
