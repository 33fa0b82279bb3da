// The fin on a cart of Sec. 3.2.3.5 (Fig. 3.11-3.12): the averaged force
// against the foil plugin and an independent quadrature, and the period
// means of the MuJoCo cart speed against the directly averaged dynamics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "plugins/foil/foil_plugin.h"
#include "plugins/gait_servo/gait_servo_plugin.h"
#include "plugins/host/simulation.h"
#include "runner/averaging/cart_fin_run.h"

namespace finwing::averaging {
namespace {

std::string ModelPath(const std::string& file) {
  const char* dir = std::getenv("FINWING_MODELS");
  return std::string(dir ? dir : "models") + "/" + file;
}

CartFin FromModel(Simulation& sim) {
  CartFin c;
  c.section = sim.plugins().All<FoilPlugin>()[0]->section();
  c.v_inf = sim.plugins().medium("test").velocity;
  c.mass = 7;
  return c;
}

TEST(CartFin, ForceIsTheFoilPluginsForceOnTheCart) {
  auto sim = Simulation::Load(ModelPath("cart_fin.xml"));
  const CartFin c = FromModel(*sim);
  EXPECT_DOUBLE_EQ(c.section.rho * c.section.chord, 2.0);  // rho l = 2
  EXPECT_NEAR((c.v_inf - Eigen::Vector3d(-0.15, 0, 0)).norm(), 0, 1e-15);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  mjData* d = sim->data();
  for (int trial = 0; trial < 20; ++trial) {
    d->qpos[0] = 5 * u(rng);
    d->qpos[1] = 1.5 * u(rng);
    d->qpos[2] = 0.5 * u(rng);
    d->qvel[0] = 2 * u(rng);
    d->qvel[1] = 1.5 * u(rng);
    d->qvel[2] = 0.5 * u(rng);
    sim->Forward();
    // The pitch rate does not move the quarter-chord point.
    EXPECT_NEAR(d->qfrc_passive[0],
                CartFinForce(c, d->qvel[0], d->qvel[1], d->qpos[2]),
                1e-12 * (1 + std::fabs(d->qfrc_passive[0])));
  }
}

TEST(CartFin, AveragedForceMatchesAFineMidpointRule) {
  auto sim = Simulation::Load(ModelPath("cart_fin.xml"));
  const CartFin c = FromModel(*sim);
  const auto waves =
      sim->plugins().All<GaitServoPlugin>()[0]->gait().Waveforms();
  const AveragedCartForce force(c, *waves[0], *waves[1]);
  const double T = force.period();
  for (double speed : {-0.5, 0.0, 0.7, 1.0, 2.5}) {
    const int n = 200000;
    double sum = 0;
    for (int k = 0; k < n; ++k) {
      const double t = (k + 0.5) * T / n;
      sum +=
          CartFinForce(c, speed, waves[0]->At(t).rate, waves[1]->At(t).value);
    }
    EXPECT_NEAR(force(speed), sum / n, 1e-8) << "speed " << speed;
  }
}

TEST(CartFin, PeriodMeansApproachTheAveragedSpeed) {
  auto sim = Simulation::Load(ModelPath("cart_fin.xml"));
  CartFinSettings s;
  s.duration = 100;
  const CartFinResult r = RunCartFin(*sim, s);
  // Massless in effect: m = 7 along x and no inertial coupling to the fin.
  EXPECT_NEAR(r.cart.mass, 7.0, 1e-12);
  EXPECT_LT(r.coupling, 1e-12);
  // Time scales: the period T = 2 pi s (Omega = 1 rad/s) and the averaged
  // relaxation time m / |dF/du| at the terminal speed, about 6 s, which the
  // speed settles in from rest.
  EXPECT_NEAR(r.period, 2 * M_PI, 1e-12);
  ASSERT_TRUE(std::isfinite(r.terminal_speed));
  EXPECT_GT(r.static_force, 0);  // thrust against the stream
  EXPECT_GT(r.relaxation_time, 3);
  EXPECT_LT(r.relaxation_time, 12);
  // Tolerance: the averaged model is first order in the ratio of the period
  // to the relaxation time times the fluctuating force over the mean one;
  // here the difference of the period means is below 0.2 % of the terminal
  // speed once ten relaxation times have passed, and below 1 % on the way.
  double late = 0, all = 0;
  int late_periods = 0;
  for (size_t k = 0; k < r.period_start.size(); ++k) {
    const double diff =
        std::fabs(r.mean_speed_actual[k] - r.mean_speed_averaged[k]);
    all = std::max(all, diff);
    if (r.period_start[k] >= 10 * r.relaxation_time) {
      late = std::max(late, diff);
      ++late_periods;
    }
  }
  std::printf(
      "T = %.4f s, relaxation %.3f s, terminal %.6f m/s; period means "
      "differ by <= %.2e (all), %.2e (after 10 relaxation times, %d "
      "periods)\n",
      r.period, r.relaxation_time, r.terminal_speed, all, late, late_periods);
  EXPECT_GE(late_periods, 3);
  EXPECT_LT(late, 2e-3 * r.terminal_speed);
  EXPECT_LT(all, 1e-2 * r.terminal_speed);
  EXPECT_NEAR(r.mean_speed_actual.back(), r.terminal_speed,
              2e-3 * r.terminal_speed);
  // The speed did change: from rest to the terminal speed.
  EXPECT_LT(r.mean_speed_actual.front(), 0.6 * r.terminal_speed);
}

}  // namespace
}  // namespace finwing::averaging
