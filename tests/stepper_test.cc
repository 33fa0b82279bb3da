// finwing's own steppers on the hooked pipeline: convergence orders.
#include <gtest/gtest.h>

#include <cmath>

#include "plugins/host/simulation.h"
#include "tests/test_models.h"

namespace finwing {
namespace {

// A free foil in a stream with lift, linear drag and added mass: smooth
// dynamics exercising every hook.
std::vector<double> FinalState(Integrator integrator, double dt, double t_end) {
  auto sim = Simulation::FromXml(
      test::OneFoilModel(
          "xyz", "site=wing_qc chord=0.2 cl=1.2 cd=0 cd_linear=0.3",
          "density=1000 velocity=-1,0.2,0",
          test::Plugin("added_mass", "am", "foils=wing"), "", 2.0, 0.05),
      "order.xml");
  sim->set_integrator(integrator);
  sim->set_timestep(dt);
  sim->data()->qpos[2] = 0.3;
  sim->data()->qvel[2] = 1.0;
  const long steps = std::lround(t_end / dt);
  for (long i = 0; i < steps; ++i) sim->Step();
  const mjData* d = sim->data();
  return {d->qpos[0], d->qpos[1], d->qpos[2],
          d->qvel[0], d->qvel[1], d->qvel[2]};
}

double Error(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0;
  for (size_t i = 0; i < a.size(); ++i) e = std::max(e, std::fabs(a[i] - b[i]));
  return e;
}

TEST(Steppers, Rk4IsFourthOrder) {
  const double t = 0.64;
  const auto ref = FinalState(Integrator::kRK4, 1e-4, t);
  const double e1 = Error(FinalState(Integrator::kRK4, 8e-3, t), ref);
  const double e2 = Error(FinalState(Integrator::kRK4, 4e-3, t), ref);
  const double e3 = Error(FinalState(Integrator::kRK4, 2e-3, t), ref);
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.4);
  EXPECT_NEAR(std::log2(e2 / e3), 4.0, 0.4);
}

TEST(Steppers, SemiImplicitEulerIsFirstOrder) {
  const double t = 0.64;
  const auto ref = FinalState(Integrator::kRK4, 2.5e-5, t);
  // Asymptotic range: below ~5e-4 s the fast chordwise drag mode is
  // resolved.
  const double e1 = Error(FinalState(Integrator::kEuler, 2.5e-4, t), ref);
  const double e2 = Error(FinalState(Integrator::kEuler, 1.25e-4, t), ref);
  const double e3 = Error(FinalState(Integrator::kEuler, 6.25e-5, t), ref);
  EXPECT_NEAR(std::log2(e1 / e2), 1.0, 0.15);
  EXPECT_NEAR(std::log2(e2 / e3), 1.0, 0.15);
}

TEST(Steppers, DivergenceStopsWithTimeJointAndCause) {
  // A light foil with an absurd time step under Euler blows up.
  auto sim = Simulation::FromXml(
      test::OneFoilModel("xyz", "site=wing_qc chord=0.5 cl=6 cd=2 cd_linear=50",
                         "density=1000 velocity=-5,0,0",
                         test::Plugin("added_mass", "am", "foils=wing"), "",
                         0.01, 1e-4),
      "diverge.xml");
  sim->set_integrator(Integrator::kEuler);
  sim->set_timestep(0.5);
  try {
    for (int i = 0; i < 1000; ++i) sim->Step();
    FAIL() << "did not diverge";
  } catch (const SimulationError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("diverge.xml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("t = "), std::string::npos) << msg;
    EXPECT_NE(msg.find("joint '"), std::string::npos) << msg;
    EXPECT_NE(msg.find("time step"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace finwing
