// finwing.buoyancy under plain mj_step: a body as dense as the water stays
// where it is, a lighter one rises (a heavier sinks) at g (rho V - m) / m,
// and the force acts at the centre of buoyancy, so a body with it above its
// centre of mass rights itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "plugins/buoyancy/buoyancy_plugin.h"
#include "plugins/config/number_text.h"
#include "plugins/host/simulation.h"
#include "tests/test_models.h"

namespace finwing {
namespace {

constexpr double kRho = 1000, kVolume = 0.002;

// A sphere "hull" of mass `mass` and volume kVolume on `joint`, its centre
// of mass at the body origin and its centre of buoyancy at (0, 0, cob_z).
std::unique_ptr<Simulation> Hull(const std::string& joint, double mass,
                                 double cob_z = 0) {
  const std::string xml =
      R"(<mujoco model="hull"><option timestep="0.001" gravity="0 0 -9.81"/>
  <extension>)" +
      test::Plugin("medium", "medium", "density=" + FormatNumber(kRho)) +
      test::Plugin("buoyancy", "hull_buoyancy",
                   "body=hull volume=" + FormatNumber(kVolume) + " cob=0,0," +
                       FormatNumber(cob_z)) +
      R"(</extension>
  <worldbody><body name="hull" pos="0 0 -1">)" +
      joint + R"(<inertial pos="0 0 0" mass=")" + FormatNumber(mass) +
      R"(" diaginertia="0.02 0.03 0.04"/>
    <geom type="sphere" size="0.078" contype="0" conaffinity="0"/>
  </body></worldbody></mujoco>)";
  return Simulation::FromXml(xml, "hull.xml");
}

double G(const mjModel* m) { return -m->opt.gravity[2]; }

TEST(BuoyancyModel, ABodyAsDenseAsTheWaterStaysAtRest) {
  auto sim = Hull("<freejoint/>", kRho * kVolume);
  const mjModel* m = sim->model();
  mjData* d = sim->data();
  const double z0 = d->qpos[2];
  for (int i = 0; i < 1000; ++i) mj_step(m, d);
  for (int i = 0; i < m->nv; ++i) EXPECT_NEAR(d->qvel[i], 0, 1e-12) << i;
  EXPECT_NEAR(d->qpos[2], z0, 1e-12);
  const auto* plugin = sim->plugins().Find<BuoyancyPlugin>("hull_buoyancy");
  EXPECT_NEAR(plugin->force().z(), kRho * kVolume * G(m), 1e-12);
}

TEST(BuoyancyModel, ALighterBodyRisesAHeavierSinksAsTheLawSays) {
  for (const double mass : {1.5, 0.5, 2.5}) {
    auto sim = Hull("<freejoint/>", mass);
    const mjModel* m = sim->model();
    mjData* d = sim->data();
    const double a = G(m) * (kRho * kVolume - mass) / mass;
    mj_forward(m, d);
    EXPECT_NEAR(d->qacc[2], a, 1e-12 * G(m)) << mass;
    for (int i = 0; i < 500; ++i) mj_step(m, d);
    EXPECT_NEAR(d->qvel[2], a * d->time, 1e-10) << mass;
    EXPECT_NEAR(d->qvel[0], 0, 1e-12);
    EXPECT_NEAR(d->qvel[3], 0, 1e-12);  // no moment about the centroid
  }
}

TEST(BuoyancyModel, ACentreOfBuoyancyAboveTheMassRightsTheBody) {
  const double h = 0.05, theta0 = 0.3;
  auto sim = Hull(R"(<joint name="roll" type="hinge" axis="0 1 0"/>)",
                  kRho * kVolume, h);
  const mjModel* m = sim->model();
  mjData* d = sim->data();
  d->qpos[0] = theta0;
  mj_forward(m, d);
  // The lever arm h sin(theta) of the upward force rho V g at the cob.
  const double moment = -kRho * kVolume * G(m) * h * std::sin(theta0);
  EXPECT_NEAR(d->qfrc_passive[0], moment, 1e-12);
  mjtNum inertia = 0;  // MuJoCo's 1x1 mass matrix: I_yy + armature
  mj_fullM(m, d, &inertia);
  EXPECT_NEAR(d->qacc[0], moment / inertia, 1e-12);
  // Released at rest, it swings through upright to the other side.
  double lowest = theta0, highest = theta0;
  for (int i = 0; i < 1200; ++i) {
    mj_step(m, d);
    lowest = std::min(lowest, d->qpos[0]);
    highest = std::max(highest, d->qpos[0]);
  }
  EXPECT_LT(lowest, -0.95 * theta0);
  EXPECT_LT(highest, 1.01 * theta0);
}

TEST(BuoyancyModel, ACentreOfBuoyancyBelowTheMassCapsizesIt) {
  auto sim =
      Hull(R"(<joint type="hinge" axis="0 1 0"/>)", kRho * kVolume, -0.05);
  sim->data()->qpos[0] = 0.1;
  mj_forward(sim->model(), sim->data());
  EXPECT_GT(sim->data()->qacc[0], 0);  // away from upright
}

}  // namespace
}  // namespace finwing
