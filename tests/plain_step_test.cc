// finwing's engine plugins under plain mj_step: the motion equals that of the
// hooked stepper (added mass inside MuJoCo's mass matrix) to round-off, with
// Euler and RK4, at the tuna's mass ratios and at a large one; the solve in
// MuJoCo's actuation stage equals the solve after the passive forces; mj_step
// on a bare mjModel/mjData equals finwing's own Simulation::Step; the servo's
// torques are MuJoCo's actuator forces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "plugins/gait_servo/gait_servo_plugin.h"
#include "plugins/host/accelerations.h"
#include "plugins/host/simulation.h"
#include "tests/test_models.h"

namespace finwing {
namespace {

const std::string kTuna = std::string(FINWING_MODELS_DIR) + "/tuna.xml";

std::unique_ptr<Simulation> StartedTuna(Integrator integrator,
                                        Stepper stepper) {
  auto sim = Simulation::Load(kTuna);
  sim->set_integrator(integrator);
  sim->set_stepper(stepper);
  sim->plugins().All<GaitServoPlugin>()[0]->SetStateOnPath(sim->model(),
                                                           sim->data());
  sim->data()->qvel[0] = 0.3;
  return sim;
}

double MaxStateDifference(const mjModel* m, const mjData* a, const mjData* b) {
  double e = 0;
  for (int i = 0; i < m->nq; ++i)
    e = std::max(e, std::fabs(a->qpos[i] - b->qpos[i]));
  for (int i = 0; i < m->nv; ++i) {
    e = std::max(e, std::fabs(a->qvel[i] - b->qvel[i]) / 100.0);
  }
  return e;
}

class PlainStep : public ::testing::TestWithParam<Integrator> {};

TEST_P(PlainStep, AgreesWithTheHookedStepperToRoundOff) {
  auto plain = StartedTuna(GetParam(), Stepper::kMuJoCo);
  auto hooked = StartedTuna(GetParam(), Stepper::kHooked);
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {  // 2 s, 30 tail beats
    plain->Step();
    hooked->Step();
    worst = std::max(worst, MaxStateDifference(plain->model(), plain->data(),
                                               hooked->data()));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(plain->data()->qpos[0], 1.0);  // it swims
}

TEST_P(PlainStep, AppliedForcesAgreeWithTheHookedStepper) {
  // The solve adds qfrc_applied and J^T xfrc_applied to the smooth force;
  // the hooked stepper leaves both to MuJoCo.
  auto plain = StartedTuna(GetParam(), Stepper::kMuJoCo);
  auto hooked = StartedTuna(GetParam(), Stepper::kHooked);
  const int fin = mj_name2id(plain->model(), mjOBJ_BODY, "fin1");
  ASSERT_GT(fin, 0);
  for (Simulation* sim : {plain.get(), hooked.get()}) {
    mjtNum* w = sim->data()->xfrc_applied + 6 * fin;
    w[1] = 40.0;  // N along y
    w[5] = 3.0;   // N m about z
    sim->data()->qfrc_applied[2] = -5.0;
  }
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    plain->Step();
    hooked->Step();
    worst = std::max(worst, MaxStateDifference(plain->model(), plain->data(),
                                               hooked->data()));
  }
  EXPECT_LT(worst, 1e-9);
  // The applied forces move it: without them the tuna swims straight.
  auto free_tuna = StartedTuna(GetParam(), Stepper::kMuJoCo);
  for (int i = 0; i < 1000; ++i) free_tuna->Step();
  EXPECT_GT(std::fabs(plain->data()->qpos[2] - free_tuna->data()->qpos[2]),
            1e-2);
}

TEST_P(PlainStep, SolvesAlikeInTheActuationAndThePassiveStage) {
  // The tuna's actuators are all the servo's: the solve runs in MuJoCo's
  // actuation stage with its qfrc_bias. One idle motor more sends it to the
  // end of the passive stage, with mj_rne and mj_fwdActuation of its own.
  std::ifstream in(kTuna);
  std::string xml((std::istreambuf_iterator<char>(in)),
                  std::istreambuf_iterator<char>());
  const std::string actuators = "<actuator>";
  const size_t at = xml.find(actuators);
  ASSERT_NE(at, std::string::npos);
  xml.insert(at + actuators.size(), "<motor name=\"idle\" joint=\"fin1\"/>");
  const std::string dir = std::string(FINWING_MODELS_DIR);
  auto actuation = StartedTuna(GetParam(), Stepper::kMuJoCo);
  auto passive = Simulation::FromXml(xml, kTuna, dir);
  passive->set_integrator(GetParam());
  passive->plugins().All<GaitServoPlugin>()[0]->SetStateOnPath(passive->model(),
                                                               passive->data());
  passive->data()->qvel[0] = 0.3;
  ASSERT_TRUE(
      actuation->plugins().solver().InActuationStage(actuation->model()));
  ASSERT_FALSE(passive->plugins().solver().InActuationStage(passive->model()));
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    actuation->Step();
    passive->Step();
    worst =
        std::max(worst, MaxStateDifference(actuation->model(),
                                           actuation->data(), passive->data()));
  }
  EXPECT_LT(worst, 1e-9);
}

TEST_P(PlainStep, AgreesWithTheHookedStepperAtALargeMassRatio) {
  // A 10 g foil of chord 0.2 m in water: its added mass m_A2 = pi rho l^2 is
  // about 12,600 times its mass. Its centre of mass lies behind the
  // quarter-chord point (MuJoCo would otherwise store its mass matrix as
  // diagonal, which the hooked stepper cannot extend).
  std::string xml = test::OneFoilModel(
      "xyz", "site=wing_qc chord=0.2 cl=1.2 cd=0 cd_linear=0.3",
      "density=1000 velocity=-1,0.2,0",
      test::Plugin("added_mass", "am", "foils=wing"), "", 0.01, 0.02);
  const std::string centred = "<inertial pos=\"0 0 0\"";
  xml.replace(xml.find(centred), centred.size(), "<inertial pos=\"-0.05 0 0\"");
  auto plain = Simulation::FromXml(xml, "mass_ratio.xml");
  auto hooked = Simulation::FromXml(xml, "mass_ratio.xml");
  for (auto* sim : {plain.get(), hooked.get()}) {
    sim->set_integrator(GetParam());
    sim->set_timestep(1e-4);
    sim->data()->qpos[2] = 0.3;
    sim->data()->qvel[2] = 1.0;
  }
  hooked->set_stepper(Stepper::kHooked);
  for (int i = 0; i < 5000; ++i) {
    plain->Step();
    hooked->Step();
  }
  EXPECT_LT(MaxStateDifference(plain->model(), plain->data(), hooked->data()),
            1e-9);
  EXPECT_GT(std::fabs(plain->data()->qvel[0]), 1e-3);  // the stream moves it
}

TEST(HookedStepper, RefusesAMassMatrixStoredAsDiagonal) {
  // A foil whose centre of mass is on its joints: MuJoCo stores no coupling
  // between its dofs, so the hooked stepper has nowhere to put the added
  // mass's; the default stepper needs none.
  auto sim = Simulation::FromXml(
      test::OneFoilModel("xyz", "site=wing_qc chord=0.2 cl=1 cd=0",
                         "density=1000",
                         test::Plugin("added_mass", "am", "foils=wing")),
      "simple.xml");
  try {
    sim->set_stepper(Stepper::kHooked);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("simple.xml"), std::string::npos)
        << e.what();
  }
  for (int i = 0; i < 10; ++i) sim->Step();
}

// Simulation::Step without its kink location (docs/timestep.md) is mj_step.
TEST_P(PlainStep, BareMjStepEqualsSimulationStep) {
  auto sim = StartedTuna(GetParam(), Stepper::kMuJoCo);
  sim->set_locate_kinks(false);
  mjModel* m = mj_copyModel(nullptr, sim->model());
  mjData* d = mj_makeData(m);
  mj_copyData(d, m, sim->data());
  for (int i = 0; i < 500; ++i) {
    sim->Step();
    mj_step(m, d);
  }
  EXPECT_EQ(MaxStateDifference(m, d, sim->data()), 0.0);
  mj_deleteData(d);
  mj_deleteModel(m);
}

INSTANTIATE_TEST_SUITE_P(Integrators, PlainStep,
                         ::testing::Values(Integrator::kRK4,
                                           Integrator::kEuler),
                         [](const auto& info) {
                           return info.param == Integrator::kRK4 ? "RK4"
                                                                 : "Euler";
                         });

TEST(PlainStepServo, TorquesAreActuatorForcesAndTheShapeFollowsItsPath) {
  auto sim = StartedTuna(Integrator::kRK4, Stepper::kMuJoCo);
  const mjModel* m = sim->model();
  const mjData* d = sim->data();
  const GaitServoPlugin& servo = *sim->plugins().All<GaitServoPlugin>()[0];
  double worst_path = 0, largest = 0;
  for (int i = 0; i < 1000; ++i) {
    sim->Step();
    const auto paths = servo.JointPaths(d->time);
    for (size_t k = 0; k < paths.size(); ++k) {
      const int dof = servo.dofs()[k];
      worst_path = std::max(
          worst_path, std::fabs(d->qpos[m->jnt_qposadr[servo.joint_ids()[k]]] -
                                paths[k].value));
      const int a = servo.actuators()[k];
      largest = std::max(largest, std::fabs(d->actuator_force[a]));
      EXPECT_DOUBLE_EQ(d->qfrc_actuator[dof],
                       d->actuator_force[a] * m->actuator_gear[6 * a]);
    }
  }
  EXPECT_LT(worst_path, 1e-6);
  EXPECT_GT(largest, 100.0);
  // The actuatorfrc sensors read the servo's torques.
  const int sensor = mj_name2id(m, mjOBJ_SENSOR, "fin1_torque");
  ASSERT_GE(sensor, 0);
  sim->Forward();
  EXPECT_DOUBLE_EQ(d->sensordata[m->sensor_adr[sensor]],
                   d->actuator_force[servo.actuators()[1]]);
}

// The live gait is plugin_state: mj_resetData gives the run of a new mjData,
// mj_setState of a saved state its continuation; Simulation::Reset keeps the
// gait a run set.
TEST(PluginState, ResetAndSetStateGiveTheRunsOfTheState) {
  auto sim = Simulation::Load(kTuna);
  mjModel* m = sim->mutable_model();
  mjData* d = sim->data();
  GaitServoPlugin& servo = *sim->plugins().All<GaitServoPlugin>()[0];
  const double model_period = servo.gait().period();
  mjData* fresh = mj_makeData(m);
  servo.SetGait({{"omega_hz", "5"}}, "test");
  EXPECT_DOUBLE_EQ(servo.gait().period(), 0.2);
  sim->Reset();
  EXPECT_DOUBLE_EQ(servo.gait().period(), 0.2);
  for (int i = 0; i < 50; ++i) mj_step(m, d);
  mj_resetData(m, d);
  EXPECT_EQ(servo.gait().period(), model_period);
  for (int i = 0; i < 200; ++i) {
    mj_step(m, d);
    mj_step(m, fresh);
  }
  EXPECT_EQ(MaxStateDifference(m, d, fresh), 0.0);

  servo.SetGait({{"omega_hz", "6"}}, "test");
  const int spec = mjSTATE_FULLPHYSICS;
  std::vector<mjtNum> saved(mj_stateSize(m, spec));
  mj_getState(m, d, saved.data(), spec);
  for (int i = 0; i < 200; ++i) mj_step(m, d);
  mj_setState(m, fresh, saved.data(), spec);
  for (int i = 0; i < 200; ++i) mj_step(m, fresh);
  EXPECT_EQ(MaxStateDifference(m, d, fresh), 0.0);
  mj_deleteData(fresh);
}

}  // namespace
}  // namespace finwing
