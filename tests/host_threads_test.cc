// Several models in several threads in one process: each gives exactly what
// it gives alone.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "plugins/host/simulation.h"
#include "tests/test_models.h"

namespace finwing {
namespace {

std::vector<double> RunModel(const std::string& xml, int steps) {
  auto sim = Simulation::FromXml(xml, "thread.xml");
  sim->data()->qvel[0] = 0.5;
  for (int i = 0; i < steps; ++i) sim->Step();
  const mjData* d = sim->data();
  std::vector<double> out(d->qpos, d->qpos + sim->model()->nq);
  out.insert(out.end(), d->qvel, d->qvel + sim->model()->nv);
  return out;
}

TEST(Threads, TwoModelsAtOnceMatchAlone) {
  const std::string a = test::OneFoilModel(
      "xyz", "site=wing_qc chord=0.2 cl=1.5 cd=1 cd_linear=0.2",
      "density=1000 velocity=-1,0.2,0");
  const std::string b = test::OneFoilModel(
      "xz", "site=wing_qc chord=0.1 span=0.3 cl=0.5 cd=2 bd=0.01",
      "density=1.2 velocity=3,0,0");
  const int steps = 3000;
  const auto alone_a = RunModel(a, steps);
  const auto alone_b = RunModel(b, steps);
  std::vector<double> together_a, together_b;
  std::thread ta([&] { together_a = RunModel(a, steps); });
  std::thread tb([&] { together_b = RunModel(b, steps); });
  ta.join();
  tb.join();
  EXPECT_EQ(alone_a, together_a);
  EXPECT_EQ(alone_b, together_b);
  EXPECT_NE(alone_a, alone_b);
}

}  // namespace
}  // namespace finwing
