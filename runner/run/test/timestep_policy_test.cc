// The time-step policy: each rule of ChooseTimestep, the time constant of
// models whose eigenvalues are known in closed form, and the check during a
// run that shortens the step when the state asks for it.
#include "runner/run/timestep_policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "runner/run/gait_run.h"

namespace finwing::run {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ChooseTimestep, TheTightestRuleGivesAWholeNumberOfStepsAPeriod) {
  const TimestepPolicy p;  // 48 a period, 0.03 rad, c = 0.5
  const double inf = std::numeric_limits<double>::infinity();
  // 1 Hz: the 1 ms bound, 1000 steps.
  TimestepChoice c = ChooseTimestep(1.0, 0.1, inf, 1e-3, p);
  EXPECT_EQ(c.steps_per_period, 1000);
  EXPECT_EQ(c.rule, TimestepRule::kUpperBound);
  EXPECT_DOUBLE_EQ(c.timestep, 1e-3);
  // 40 Hz, 55 deg sine: rate a Omega, n = ceil(2 pi a / 0.03) = 202.
  const double a = 55 * kPi / 180, omega = 2 * kPi * 40;
  c = ChooseTimestep(1 / 40.0, a * omega, inf, 1e-3, p);
  EXPECT_EQ(c.steps_per_period, 202);
  EXPECT_EQ(c.rule, TimestepRule::kStroke);
  EXPECT_DOUBLE_EQ(c.timestep, 1 / 40.0 / 202);
  // A small stroke at 40 Hz: 48 a period.
  c = ChooseTimestep(1 / 40.0, 1e-3, inf, 1e-3, p);
  EXPECT_EQ(c.steps_per_period, 48);
  EXPECT_EQ(c.rule, TimestepRule::kPeriod);
  // A time constant of 1e-4 s: dt <= 5e-5 s, n = 500 at 40 Hz.
  c = ChooseTimestep(1 / 40.0, 1e-3, 1e-4, 1e-3, p);
  EXPECT_EQ(c.steps_per_period, 500);
  EXPECT_EQ(c.rule, TimestepRule::kTimeConstant);
  EXPECT_LE(c.timestep, 0.5 * 1e-4 * (1 + 1e-12));
  // The policy's own bound replaces the model's timestep.
  TimestepPolicy bounded = p;
  bounded.max_timestep = 2e-3;
  c = ChooseTimestep(1.0, 0.1, inf, 1e-3, bounded);
  EXPECT_EQ(c.steps_per_period, 500);
  EXPECT_EQ(c.rule, TimestepRule::kUpperBound);
  // The divisor halves the step and keeps the rule.
  TimestepPolicy halved = p;
  halved.divisor = 2;
  c = ChooseTimestep(1 / 40.0, a * omega, inf, 1e-3, halved);
  EXPECT_EQ(c.steps_per_period, 404);
  EXPECT_EQ(c.rule, TimestepRule::kStroke);
}

TEST(ChooseTimestep, WithoutAGaitTheBoundOrTheTimeConstant) {
  const TimestepPolicy p;
  TimestepChoice c = ChooseTimestep(0, 0, 1.0, 2e-3, p);
  EXPECT_DOUBLE_EQ(c.timestep, 2e-3);
  EXPECT_EQ(c.rule, TimestepRule::kUpperBound);
  EXPECT_EQ(c.steps_per_period, 0);
  c = ChooseTimestep(0, 0, 1e-3, 2e-3, p);
  EXPECT_DOUBLE_EQ(c.timestep, 5e-4);
  EXPECT_EQ(c.rule, TimestepRule::kTimeConstant);
}

TEST(ChooseTimestep, RefusesAStepNoFixedExplicitStepShouldChase) {
  const TimestepPolicy p;
  // 1e-9 s time constant at 1 Hz: 2e9 steps a period.
  EXPECT_THROW(ChooseTimestep(1.0, 0, 1e-9, 1e-3, p), ConfigError);
  EXPECT_THROW(ChooseTimestep(0, 0, 1e-9, 1e-3, p), ConfigError);
  try {
    ChooseTimestep(1.0, 0, 1e-9, 1e-3, p);
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--timestep"), std::string::npos);
  }
}

std::unique_ptr<Simulation> Slide(const std::string& joint_attributes,
                                  double timestep = 1e-3) {
  const std::string xml =
      "<mujoco><option timestep=\"" + std::to_string(timestep) +
      "\" integrator=\"RK4\" gravity=\"0 0 0\"/><worldbody><body>"
      "<joint name=\"x\" type=\"slide\" axis=\"1 0 0\" " +
      joint_attributes +
      "/><geom type=\"sphere\" size=\"0.1\" mass=\"2\"/></body></worldbody>"
      "</mujoco>";
  return Simulation::FromXml(xml, "slide.xml");
}

TEST(FastestTimeConstant, ADamperIsMassOverDamping) {
  // m x'' = -b x': lambda = -b / m, tau = m / b = 2 / 50.
  auto sim = Slide("damping=\"50\"");
  sim->Forward(false);
  EXPECT_NEAR(FastestTimeConstant(*sim, {0}), 2.0 / 50, 1e-6);
}

TEST(FastestTimeConstant, ASpringIsOneOverItsAngularFrequency) {
  // m x'' = -k x: lambda = +-i sqrt(k / m), tau = sqrt(m / k) = 0.1.
  auto sim = Slide("stiffness=\"200\"");
  sim->Forward(false);
  EXPECT_NEAR(FastestTimeConstant(*sim, {0}), std::sqrt(2.0 / 200), 1e-6);
  // The state is left as it was.
  EXPECT_EQ(sim->data()->qpos[0], 0);
  EXPECT_EQ(sim->data()->qvel[0], 0);
}

TEST(FastestTimeConstant, NoDynamicsIsInfinite) {
  auto sim = Slide("");
  sim->Forward(false);
  EXPECT_TRUE(std::isinf(FastestTimeConstant(*sim, {0})));
  EXPECT_TRUE(std::isinf(FastestTimeConstant(*sim, {})));
}

TEST(GaitRunTimestep, AStiffModelGetsTheTimeConstantsStep) {
  // tau = m / b = 2 / 4000 = 5e-4 s: the model's 1 ms would be far too long
  // for accuracy (RK4 is stable to dt / tau = 2.78), so the run takes
  // 0.5 tau.
  auto sim = Slide("damping=\"4000\"");
  RunSettings s;
  s.duration = 0.2;
  s.average_from = 0;
  s.initial_speed = 1;
  GaitRun run(*sim, s);
  const RunSummary summary = run.Run();
  ASSERT_EQ(summary.timesteps.size(), 1u);
  EXPECT_EQ(summary.timesteps[0].choice.rule, TimestepRule::kTimeConstant);
  EXPECT_NEAR(summary.timesteps[0].choice.timestep, 2.5e-4, 1e-9);
  EXPECT_EQ(summary.steps, 800);
}

TEST(GaitRunTimestep, TheOverrideWinsAndIsReported) {
  auto sim = Slide("damping=\"4000\"");
  RunSettings s;
  s.duration = 0.2;
  s.average_from = 0;
  s.timestep = 1e-4;
  GaitRun run(*sim, s);
  const RunSummary summary = run.Run();
  ASSERT_EQ(summary.timesteps.size(), 1u);
  EXPECT_EQ(summary.timesteps[0].choice.rule, TimestepRule::kOverride);
  EXPECT_EQ(summary.steps, 2000);
  EXPECT_NE(DescribeTimesteps(summary.timesteps).find("--timestep"),
            std::string::npos);
}

}  // namespace
}  // namespace finwing::run
