// A MuJoCo model as a MechanicalSystem for the numerical symmetric product:
// M(q) from MuJoCo's composite rigid body algorithm (mj_crb, mj_fullM), the
// Christoffel force c(q; v, v) from mj_rne at velocity v (Coriolis and
// centrifugal terms; gravity cancels in the polarisation), the inputs as unit
// generalised forces on chosen joints, and the drift from finwing's hooked
// forward pass with every vibration plugin's vibrational part turned off
// (passive forces, damping, foils and state feedback stay on).
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "plugins/host/simulation.h"
#include "plugins/vibration/vibration_plugin.h"
#include "runner/averaging/mechanical_system.h"

namespace finwing::averaging {

class MujocoSystem : public MechanicalSystem {
 public:
  // `sim` must outlive this. Every joint must be a hinge or a slide (q is
  // then qpos = the generalised coordinates) and no plugin may add to the
  // mass matrix (the Christoffel symbols come from mj_rne, which knows only
  // the rigid bodies). `inputs` names the input joints. Throws ConfigError.
  MujocoSystem(Simulation& sim, const std::vector<std::string>& inputs);
  ~MujocoSystem() override;
  MujocoSystem(const MujocoSystem&) = delete;
  MujocoSystem& operator=(const MujocoSystem&) = delete;

  int dof() const override { return m_->nv; }
  int inputs() const override { return static_cast<int>(input_dofs_.size()); }
  std::vector<std::string> coordinate_names() const override;
  Eigen::MatrixXd MassMatrix(const Eigen::VectorXd& q) const override;
  Eigen::VectorXd QuadraticForce(const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& v) const override;
  Eigen::VectorXd InputForce(int i, const Eigen::VectorXd& q) const override;
  Eigen::VectorXd DriftAcceleration(const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& qd) const override;

  // The model's qpos0.
  Eigen::VectorXd DefaultConfiguration() const;
  // Parses "JOINT=VALUE,..." (VALUE in m or rad, or with a 'deg' suffix) over
  // DefaultConfiguration(); `option` names the option in messages.
  Eigen::VectorXd ParseConfiguration(const std::string& text,
                                     const std::string& option) const;

 private:
  Simulation& sim_;
  const mjModel* m_;
  mjData* scratch_;  // for M and mj_rne, apart from the simulation's data
  std::vector<int> input_dofs_;
  std::vector<VibrationPlugin*> vibration_;
};

// Absolute angles of planar chains: p = A q, where the absolute angle of a
// hinge is the sum of its own and its ancestors' hinge angles about parallel
// axes (world frame at the configuration of `d`); other coordinates map to
// themselves. Vectors (input vector fields, symmetric products, the
// right-hand sides) transform by A. `names` gets "<joint>_abs" for hinges.
Eigen::MatrixXd AbsoluteAngleMap(const mjModel* m, const mjData* d,
                                 std::vector<std::string>* names);

}  // namespace finwing::averaging
