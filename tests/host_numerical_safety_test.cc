// A run that diverges or that MuJoCo warns about stops with a SimulationError
// naming the file, the time, the joint and the likely cause; Reset() makes
// the simulation usable again.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "plugins/host/simulation.h"
#include "tests/test_models.h"

namespace finwing {
namespace {

// Steps until a SimulationError (returned with its time) or `max_steps`.
std::string StepUntilError(Simulation& sim, int max_steps, double* time) {
  for (int i = 0; i < max_steps; ++i) {
    try {
      sim.Step();
    } catch (const SimulationError& e) {
      *time = e.time();
      return e.what();
    }
  }
  return "";
}

void ExpectMentions(const std::string& msg,
                    const std::vector<std::string>& parts) {
  ASSERT_FALSE(msg.empty()) << "the run did not stop";
  for (const auto& p : parts) {
    EXPECT_NE(msg.find(p), std::string::npos) << msg << "\n  lacks: " << p;
  }
}

// A 1 kg plate in a stream: the drag relaxes its velocity at a rate
// rho l b C_D |v| / m ~ 2000 1/s and its added mass is 785 times its mass.
// A 20 ms Euler step overshoots and the velocity explodes; 0.1 ms RK4 runs.
std::string PlateInAStream() {
  return test::OneFoilModel(
      "xyz", "site=wing_qc chord=0.5 span=1 cl=6 cd=2 cd_linear=1",
      "density=1000 velocity=-2,0.3,0",
      test::Plugin("added_mass", "am", "foils=wing"), "",
      /*mass=*/1.0, /*izz=*/0.01);
}

TEST(NumericalSafety, DivergingEulerRunNamesTimeJointAndCause) {
  auto sim = Simulation::FromXml(PlateInAStream(), "diverges.xml");
  sim->set_integrator(Integrator::kEuler);
  sim->set_timestep(0.02);
  double t = -1;
  const std::string msg = StepUntilError(*sim, 10000, &t);
  ExpectMentions(msg, {"diverges.xml", "t = ", "joint '", "body 'wing'",
                       "time step 0.02 s", "added mass", "reduce"});
  EXPECT_GE(t, 0.0);
  EXPECT_LT(t, 200.0);
}

TEST(NumericalSafety, SmallerStepOfTheSameModelRuns) {
  auto sim = Simulation::FromXml(PlateInAStream(), "converges.xml");
  sim->set_timestep(0.0001);
  double t = -1;
  EXPECT_EQ(StepUntilError(*sim, 5000, &t), "");
}

TEST(NumericalSafety, NonFiniteStateIsCaughtBeforeTheStep) {
  auto sim = Simulation::FromXml(
      test::OneFoilModel("xyz", "site=wing_qc chord=0.1 cl=1 cd=1"), "nan.xml");
  sim->data()->qvel[2] = std::numeric_limits<double>::quiet_NaN();
  double t = -1;
  ExpectMentions(StepUntilError(*sim, 1, &t),
                 {"nan.xml", "t = 0 s", "velocity", "joint 'theta'"});
  sim->Reset();
  EXPECT_EQ(StepUntilError(*sim, 10, &t), "");
}

constexpr const char* kActuatedModel = R"(<mujoco>
  <option timestep="0.001" gravity="0 0 0"/>
  <worldbody><body name="arm"><joint name="shoulder" type="hinge"/>
    <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.02"/></body>
  </worldbody>
  <actuator><motor name="shoulder_motor" joint="shoulder"/></actuator>
</mujoco>)";

TEST(NumericalSafety, NonFiniteControlIsAMujocoWarning) {
  auto sim = Simulation::FromXml(kActuatedModel, "ctrl.xml");
  sim->data()->ctrl[0] = std::numeric_limits<double>::infinity();
  double t = -1;
  ExpectMentions(StepUntilError(*sim, 1, &t),
                 {"ctrl.xml", "t = 0 s", "MuJoCo warning",
                  "actuator 'shoulder_motor'", "gait servo"});
  sim->Reset();
  EXPECT_EQ(StepUntilError(*sim, 10, &t), "");
}

TEST(NumericalSafety, ContactOverflowIsAMujocoWarning) {
  // A box resting on a plane makes four contacts; a 1 KB arena holds none.
  auto sim = Simulation::FromXml(R"(<mujoco>
    <size memory="1K"/>
    <worldbody><geom type="plane" size="1 1 0.1"/>
      <body name="crate" pos="0 0 0.099"><freejoint/>
        <geom type="box" size="0.1 0.1 0.1"/></body>
    </worldbody></mujoco>)",
                                 "contacts.xml");
  double t = -1;
  ExpectMentions(StepUntilError(*sim, 10, &t),
                 {"contacts.xml", "MuJoCo warning", "<size memory>"});
}

TEST(NumericalSafety, MassLessBodyIsAMujocoWarningNamingTheJoint) {
  auto sim = Simulation::FromXml(kActuatedModel, "massless.xml");
  mjModel* m = sim->mutable_model();
  const int arm = mj_name2id(m, mjOBJ_BODY, "arm");
  m->body_mass[arm] = 0;
  for (int k = 0; k < 3; ++k) m->body_inertia[3 * arm + k] = 0;
  for (int k = 0; k < m->nv; ++k) m->dof_armature[k] = 0;
  double t = -1;
  ExpectMentions(StepUntilError(*sim, 1, &t),
                 {"massless.xml", "mass matrix is singular",
                  "joint 'shoulder' (body 'arm')"});
}

// mju_error inside MuJoCo's C code (here its stack runs out) reaches the
// caller as a SimulationError; the simulation is usable after Reset().
TEST(NumericalSafety, MujocoErrorInsideTheStepBecomesSimulationError) {
  auto sim = Simulation::FromXml(
      test::OneFoilModel("xyz", "site=wing_qc chord=0.1 cl=1 cd=1"),
      "stack.xml");
  // The stack grows down from the end of MuJoCo's arena towards the arena's
  // used part: mark all the free bytes as taken by the stack.
  mjData* d = sim->data();
  d->pstack = d->narena - d->parena;
  double t = -1;
  ExpectMentions(StepUntilError(*sim, 1, &t),
                 {"stack.xml", "t = 0", "MuJoCo error", "stack overflow"});
  sim->Reset();
  EXPECT_EQ(StepUntilError(*sim, 10, &t), "");
}

}  // namespace
}  // namespace finwing
