#include "runner/averaging/cart_fin_run.h"

#include <cmath>
#include <limits>

#include "plugins/foil/foil_plugin.h"
#include "plugins/gait_servo/gait_servo_plugin.h"

namespace finwing::averaging {
namespace {

int JointDof(const mjModel* m, const std::string& name, const char* role,
             int type, const std::string& where) {
  const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
  if (j < 0 || m->jnt_type[j] != type) {
    throw ConfigError(
        where + ": the " + role + " joint '" + name + "' is not a " +
        (type == mjJNT_SLIDE ? "slide" : "hinge") + " of the model");
  }
  return m->jnt_dofadr[j];
}

}  // namespace

CartFinResult RunCartFin(Simulation& sim, const CartFinSettings& s) {
  const mjModel* m = sim.model();
  mjData* d = sim.data();
  const std::string& where = sim.source();
  const int x_dof = JointDof(m, s.cart, "cart", mjJNT_SLIDE, where);
  const int y_dof = JointDof(m, s.heave, "heave", mjJNT_SLIDE, where);
  const int th_dof = JointDof(m, s.pitch, "pitch", mjJNT_HINGE, where);
  const auto servos = sim.plugins().All<GaitServoPlugin>();
  const auto foils = sim.plugins().All<FoilPlugin>();
  if (servos.size() != 1 || foils.size() != 1) {
    throw ConfigError(where +
                      ": the fin on a cart needs one gait_servo and "
                      "one foil plugin, found " +
                      std::to_string(servos.size()) + " and " +
                      std::to_string(foils.size()));
  }
  const GaitServoPlugin& servo = *servos[0];
  int heave = -1, pitch = -1;
  for (size_t k = 0; k < servo.dofs().size(); ++k) {
    if (servo.dofs()[k] == y_dof) heave = static_cast<int>(k);
    if (servo.dofs()[k] == th_dof) pitch = static_cast<int>(k);
  }
  if (heave < 0 || pitch < 0 || servo.body_relative()) {
    throw ConfigError(where + ": the gait servo must prescribe '" + s.heave +
                      "' and '" + s.pitch + "' with mapping=joint");
  }
  CartFinResult r;
  r.period = servo.gait().period();
  // The cart's mass along x and its coupling to the other dofs, at the
  // starting state.
  sim.Reset();
  servo.SetStateOnPath(m, d);
  sim.Forward(false);
  const Eigen::MatrixXd full = sim.MassMatrix();
  r.cart.mass = full(x_dof, x_dof);
  for (int j = 0; j < m->nv; ++j) {
    if (j != x_dof) {
      r.coupling =
          std::max(r.coupling, std::fabs(full(x_dof, j)) / r.cart.mass);
    }
  }
  r.cart.section = foils[0]->section();
  r.cart.v_inf = sim.plugins().medium("cart-fin").velocity;
  const auto waves = servo.gait().Waveforms();
  const AveragedCartForce force(r.cart, *waves[heave], *waves[pitch]);
  r.static_force = force(0.0);
  r.terminal_speed =
      r.static_force == 0
          ? 0.0
          : TerminalSpeed(force, 0.0, r.static_force > 0 ? 100.0 : -100.0);
  if (std::isfinite(r.terminal_speed)) {
    const double h = 1e-6 * (1 + std::fabs(r.terminal_speed));
    const double slope =
        (force(r.terminal_speed + h) - force(r.terminal_speed - h)) / (2 * h);
    r.relaxation_time = r.cart.mass / std::fabs(slope);
  } else {
    r.relaxation_time = std::numeric_limits<double>::quiet_NaN();
  }
  // Actual: on the paths at t = 0, cart at rest at x = 0.
  sim.set_timestep(StepForPeriod(r.period, s.max_step));
  sim.Reset();
  servo.SetStateOnPath(m, d);
  d->qpos[m->jnt_qposadr[m->dof_jntid[x_dof]]] = 0;
  d->qvel[x_dof] = 0;
  r.actual = RecordRun(sim, s.duration, s.sample, r.period);
  const double dt = r.period / s.averaged_steps_per_period;
  r.averaged = IntegrateAveragedCart(force, r.cart.mass, 0.0, 0.0, s.duration,
                                     dt, r.period);
  // Period means from displacements over each period (both sampled at the
  // period boundaries).
  const size_t periods = r.actual.mean_q.size();
  for (size_t k = 0; k < periods && k + 1 < r.averaged.x.size(); ++k) {
    r.period_start.push_back(r.actual.period_start[k]);
    r.mean_speed_actual.push_back(r.actual.mean_qd[k][x_dof]);
    r.mean_speed_averaged.push_back((r.averaged.x[k + 1] - r.averaged.x[k]) /
                                    r.period);
  }
  return r;
}

}  // namespace finwing::averaging
