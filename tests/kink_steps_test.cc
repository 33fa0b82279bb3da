// Steps that end at the kinks of (3.16): a free foil in a stream whose flow
// crosses the chord several times. Located, RK4 keeps its fourth order;
// stepped across, the error is larger and shrinks erratically.
#include <gtest/gtest.h>

#include <cmath>

#include "plugins/host/simulation.h"
#include "tests/test_models.h"

namespace finwing {
namespace {

constexpr double kEnd = 0.8;  // [s]

std::unique_ptr<Simulation> TumblingFoil() {
  auto sim = Simulation::FromXml(
      test::OneFoilModel("xyz", "site=wing_qc chord=0.2 cl=1.2 cd=2",
                         "density=1000 velocity=-1,0.2,0", "", "", 2.0, 0.05),
      "kinks.xml");
  sim->data()->qvel[2] = 60.0;  // [rad/s]: 15 crossings of the chord
  return sim;
}

struct Outcome {
  std::vector<double> state;  // x, y, theta and their rates at kEnd
  long split_steps = 0;
};

Outcome Tumble(bool locate, double dt) {
  auto sim = TumblingFoil();
  sim->set_locate_kinks(locate);
  sim->set_timestep(dt);
  const long steps = std::lround(kEnd / dt);
  for (long i = 0; i < steps; ++i) sim->Step();
  const mjData* d = sim->data();
  return {
      {d->qpos[0], d->qpos[1], d->qpos[2], d->qvel[0], d->qvel[1], d->qvel[2]},
      sim->split_steps()};
}

double Error(const Outcome& a, const Outcome& b) {
  double e = 0;
  for (size_t i = 0; i < a.state.size(); ++i) {
    e = std::max(e, std::fabs(a.state[i] - b.state[i]));
  }
  return e;
}

TEST(KinkSteps, LocatedKinksKeepRk4FourthOrder) {
  const Outcome ref = Tumble(true, 1e-5);
  const double e1 = Error(Tumble(true, 2e-3), ref);
  const double e2 = Error(Tumble(true, 1e-3), ref);
  const double e3 = Error(Tumble(true, 5e-4), ref);
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.5);
  EXPECT_NEAR(std::log2(e2 / e3), 4.0, 0.5);
}

TEST(KinkSteps, SteppingAcrossKinksIsLessAccurate) {
  const Outcome ref = Tumble(true, 1e-5);
  for (double dt : {2e-3, 1e-3, 5e-4}) {
    const Outcome located = Tumble(true, dt), across = Tumble(false, dt);
    EXPECT_GE(located.split_steps, 10);
    EXPECT_EQ(across.split_steps, 0);
    EXPECT_LT(10 * Error(located, ref), Error(across, ref)) << "dt " << dt;
  }
}

TEST(KinkSteps, AStepInPartsEndsWhereAWholeStepWould) {
  auto located = TumblingFoil(), across = TumblingFoil();
  across->set_locate_kinks(false);
  const double dt = 4e-3;
  located->set_timestep(dt);
  across->set_timestep(dt);
  for (int i = 0; i < 200; ++i) {
    located->Step();
    across->Step();
    ASSERT_EQ(located->data()->time, across->data()->time);
    ASSERT_EQ(located->timestep(), dt);
  }
  EXPECT_GT(located->split_steps(), 0);
}

}  // namespace
}  // namespace finwing
