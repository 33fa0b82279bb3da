// One evaluation of each model at the same state: MuJoCo's qacc after
// finwing's hooked forward pass (plugins and servo) against the analytic
// model's group accelerations (3.59) and the gait's shape accelerations.
// A difference here is a difference in the physics, free of integration
// error.
#include <gtest/gtest.h>

#include <random>

#include "plugins/gait_servo/gait_servo_plugin.h"
#include "plugins/host/simulation.h"
#include "runner/analytic/analytic_run.h"
#include "runner/analytic/test/analytic_fixtures.h"

namespace finwing {
namespace {

class AccelerationTest : public ::testing::TestWithParam<std::tuple<int, int>> {
};

TEST_P(AccelerationTest, PluginAndAnalyticAccelerationsAgree) {
  const auto [links, switches] = GetParam();
  fish::Morphology m = testing::IrregularFish(links);
  m.added_mass = (switches & 1) != 0;
  m.downwash = (switches & 2) != 0;
  m.velocity = Eigen::Vector3d(-0.3, 0.05, 0);
  auto sim = Simulation::FromXml(
      testing::FishXml(m,
                       "omega_hz=4 amp_deg=30 phase_deg=90 wave_deg=30 "
                       "mean_deg=5"),
      "irregular fish");
  auto* servo = sim->plugins().All<GaitServoPlugin>().at(0);
  const analytic::FishDynamics dynamics(m);
  const analytic::AnalyticFish model(dynamics, servo->gait());
  const mjModel* mm = sim->model();
  mjData* d = sim->data();
  std::mt19937 rng(3 + links);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = 3 + 2 * links;
  for (int trial = 0; trial < 20; ++trial) {
    const double t = 0.05 * trial + 0.3 * std::fabs(u(rng));
    analytic::GroupState x = {u(rng),       u(rng),     u(rng), 1.5 * u(rng),
                              0.5 * u(rng), 2 * u(rng), 0};
    Eigen::VectorXd q, qd;
    model.Full(x, t, &q, &qd);
    // MuJoCo's coordinates: hinge k turns phi_k - phi_(k-1).
    mj_resetData(mm, d);
    d->time = t;
    for (int i = 0; i < n; ++i) {
      const double prev_q = i > 3 ? q[i - 1] : 0.0;
      const double prev_v = i > 3 ? qd[i - 1] : 0.0;
      d->qpos[i] = q[i] - prev_q;
      d->qvel[i] = qd[i] - prev_v;
    }
    sim->Forward(false);
    analytic::GroupState rate;
    model.Rate(x, t, &rate);
    const Eigen::Vector3d rddot(rate[3], rate[4], rate[5]);
    const Eigen::Vector3d mj(d->qacc[0], d->qacc[1], d->qacc[2]);
    EXPECT_LT((rddot - mj).norm(), 1e-8 * (1 + rddot.norm()))
        << "L = " << links << " switches " << switches << " t = " << t
        << "\nanalytic " << rddot.transpose() << "\nMuJoCo   "
        << mj.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Models, AccelerationTest,
                         ::testing::Combine(::testing::Values(1, 2, 3),
                                            ::testing::Values(0, 1, 2, 3)));

}  // namespace
}  // namespace finwing
