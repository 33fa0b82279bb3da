// A passive callback the program installed before finwing keeps running, and
// plain mj_step on a model with added mass is reported. Own main(): the
// user's callback must be in place before finwing's first use.
#include <gtest/gtest.h>

#include <atomic>

#include "plugins/foil/foil_plugin.h"
#include "plugins/host/simulation.h"
#include "tests/test_models.h"

namespace {

std::atomic<int> g_user_calls{0};

void UserPassive(const mjModel* /*m*/, mjData* d) {
  ++g_user_calls;
  d->qfrc_passive[0] += 1.0;  // the user's own force, 1 N on the slide
}

TEST(Callback, UserCallbackStillRunsAlongsidePlugins) {
  auto sim = finwing::Simulation::FromXml(
      finwing::test::OneFoilModel("x",
                                  "site=wing_qc chord=0.1 cl=0 cd=0 "
                                  "cd_linear=2"),
      "cb.xml");
  sim->data()->qvel[0] = 1.0;
  sim->Forward();
  EXPECT_GT(g_user_calls.load(), 0);
  // Linear drag -(rho l b / 2) C_Dl v = -100 N plus the user's +1 N.
  EXPECT_NEAR(sim->data()->qfrc_passive[0], -100.0 + 1.0, 1e-9);
}

TEST(Callback, PlainMjStepWithAddedMassIsReported) {
  auto sim = finwing::Simulation::FromXml(
      finwing::test::OneFoilModel(
          "xy", "site=wing_qc chord=0.1 cl=0 cd=0", "density=1000",
          R"(<text name="finwing:added_mass:am" data="foils=wing"/>)"),
      "am.xml");
  EXPECT_EQ(sim->unhooked_evaluations(), 0);
  sim->Step();
  EXPECT_EQ(sim->unhooked_evaluations(), 0);
  mj_step(sim->model(), sim->data());
  EXPECT_GT(sim->unhooked_evaluations(), 0);
}

}  // namespace

int main(int argc, char** argv) {
  mjcb_passive = &UserPassive;
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
