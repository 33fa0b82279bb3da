// The stages of MuJoCo's pipeline that Simulation switches off at load
// (plugins/host/stages.h): which ones for the bundled models and for models
// that need a constraint, damping or stiffness; a model whose own flags would
// keep finwing's plugins from running is refused; and a run with the stages
// off, or without the step's sensors, moves exactly as one with them.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <tuple>

#include "plugins/added_mass/added_mass_plugin.h"
#include "plugins/downwash/downwash_plugin.h"
#include "plugins/gait_servo/gait_servo_plugin.h"
#include "plugins/host/simulation.h"
#include "plugins/host/stages.h"

namespace finwing {
namespace {

constexpr int kConstraint = mjDSBL_CONSTRAINT;
constexpr int kSpring = mjDSBL_SPRING;
constexpr int kDamper = mjDSBL_DAMPER;

std::string ModelPath(const std::string& name) {
  return std::string(FINWING_MODELS_DIR) + "/" + name;
}

// The model as MuJoCo compiles it, with only its own flags.
struct RawModel {
  explicit RawModel(const std::string& xml) {
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    mj_addBufferVFS(&vfs, "model.xml", xml.data(),
                    static_cast<int>(xml.size()));
    char error[1000] = "";
    m = mj_loadXML("model.xml", &vfs, error, sizeof(error));
    mj_deleteVFS(&vfs);
    EXPECT_NE(m, nullptr) << error;
  }
  ~RawModel() { mj_deleteModel(m); }
  RawModel(const RawModel&) = delete;
  RawModel& operator=(const RawModel&) = delete;
  mjModel* m = nullptr;
};

// The flags Simulation set at load: those its model has beyond MuJoCo's.
int SkippedAtLoad(const std::string& xml) {
  const RawModel raw(xml);
  const auto sim = Simulation::FromXml(xml, "model.xml");
  EXPECT_EQ(UnneededStages(sim->model()), 0);
  return sim->model()->opt.disableflags & ~raw.m->opt.disableflags;
}

// Two hinged links without finwing plugins; `joint` and `geom` are extra
// attributes of both joints and both geoms, `extra` more MJCF.
std::string Links(const std::string& joint, const std::string& geom,
                  const std::string& extra = "",
                  const std::string& option = "") {
  return R"(<mujoco><option gravity="0 0 -9.81">)" + option +
         R"(</option><worldbody>
    <body name="a"><joint name="a" type="hinge" axis="0 1 0" )" +
         joint + R"(/>
      <geom name="ga" type="capsule" fromto="0 0 0 0.3 0 0" size="0.02" )" +
         geom + R"(/>
      <body name="b" pos="0.3 0 0"><joint name="b" type="hinge" axis="0 1 0" )" +
         joint + R"(/>
        <geom name="gb" type="capsule" fromto="0 0 0 0.3 0 0" size="0.02" )" +
         geom + R"(/>
      </body></body>
    <geom name="floor" type="plane" size="1 1 0.1" pos="0 0 -1" )" +
         geom + R"(/>
  </worldbody>)" +
         extra + "</mujoco>";
}

const std::string kNoContact = R"(contype="0" conaffinity="0")";

TEST(Stages, BundledModels) {
  const std::pair<const char*, int> expected[] = {
      {"anguilliform.xml", kConstraint | kDamper},
      {"bench_three_foils.xml", kConstraint | kSpring},  // joint damping
      {"carangiform.xml", kConstraint | kDamper},
      {"cart_fin.xml", kConstraint | kDamper},
      {"foil_heave_pitch.xml", kConstraint | kDamper},
      {"ornithopter.xml", kConstraint},  // the wing's springs and dampers
      {"tuna.xml", kConstraint | kDamper},
      {"tuna_appendix.xml", kConstraint | kDamper},
      {"two_link_cart.xml", kConstraint | kSpring},  // joint damping
  };
  for (const auto& [name, flags] : expected) {
    const auto sim = Simulation::Load(ModelPath(name));
    EXPECT_EQ(sim->model()->opt.disableflags, flags)
        << name << ": " << StageNames(sim->model()->opt.disableflags);
  }
}

TEST(Stages, NamesAsInMjcf) {
  EXPECT_EQ(StageNames(0), "none");
  EXPECT_EQ(StageNames(kConstraint | kDamper), "constraint, damper");
  EXPECT_EQ(StageNames(kSpring | mjDSBL_SENSOR), "spring, sensor");
}

TEST(Stages, NothingNeededSkipsConstraintsAndDampers) {
  EXPECT_EQ(SkippedAtLoad(Links("", kNoContact)), kConstraint | kDamper);
}

TEST(Stages, EachKindOfConstraintKeepsTheConstraintStage) {
  const std::pair<const char*, std::string> models[] = {
      {"joint limit", Links(R"(range="-1 1")", kNoContact)},
      {"friction loss", Links(R"(frictionloss="0.1")", kNoContact)},
      {"contact", Links("", "")},
      {"contact of one pair",
       Links("", kNoContact,
             R"(<contact><pair geom1="floor" geom2="gb"/></contact>)")},
      {"equality",
       Links("", kNoContact,
             R"(<equality><joint joint1="a" joint2="b"/></equality>)")},
      {"tendon limit",
       Links("", kNoContact,
             R"(<tendon><fixed range="-1 1"><joint joint="a" coef="1"/>
                </fixed></tendon>)")},
  };
  for (const auto& [what, xml] : models) {
    EXPECT_EQ(SkippedAtLoad(xml), kDamper) << what;
  }
}

TEST(Stages, SleepingKeepsTheConstraintStage) {
  EXPECT_EQ(
      SkippedAtLoad(Links("", kNoContact, "", R"(<flag sleep="enable"/>)")),
      kDamper);
}

TEST(Stages, ContactsSwitchedOffByTheModelNeedNoConstraintStage) {
  EXPECT_EQ(SkippedAtLoad(Links("", "", "", R"(<flag contact="disable"/>)")),
            kConstraint | kDamper);
}

TEST(Stages, DampingOrStiffnessKeepTheirStage) {
  EXPECT_EQ(SkippedAtLoad(Links(R"(damping="0.1")", kNoContact)),
            kConstraint | kSpring);
  EXPECT_EQ(SkippedAtLoad(Links(R"(stiffness="3")", kNoContact)),
            kConstraint | kDamper);
  EXPECT_EQ(SkippedAtLoad(Links(R"(damping="0.1" stiffness="3")", kNoContact)),
            kConstraint);
  EXPECT_EQ(SkippedAtLoad(Links("", kNoContact,
                                R"(<tendon><fixed damping="0.2">
                <joint joint="a" coef="1"/></fixed></tendon>)")),
            kConstraint | kSpring);
}

TEST(Stages, ALimitWithDampingAndStiffnessSkipsNothing) {
  EXPECT_EQ(SkippedAtLoad(Links(R"(range="-1 1" damping="0.1" stiffness="3")",
                                kNoContact)),
            0);
}

TEST(Stages, ActuatorArmatureKeepsTheDampers) {
  // MuJoCo's Euler integrates implicitly for a joint with an actuator's
  // damping or armature: the damper stage decides its round-off.
  RawModel raw(
      Links("", kNoContact, R"(<actuator><motor joint="a"/></actuator>)"));
  ASSERT_NE(raw.m, nullptr);
  EXPECT_EQ(UnneededStages(raw.m), kConstraint | kDamper);
  raw.m->actuator_armature[0] = 0.01;
  EXPECT_EQ(UnneededStages(raw.m), kConstraint | kSpring);
  raw.m->opt.disableflags |= mjDSBL_EULERDAMP;
  EXPECT_EQ(UnneededStages(raw.m), kConstraint | kDamper);
}

TEST(Stages, NeverBothSpringAndDamper) {
  // Without both MuJoCo skips every passive force: gravity compensation,
  // the fluid, passive plugins.
  RawModel raw(Links("", kNoContact, "", R"(<flag spring="disable"/>)"));
  ASSERT_NE(raw.m, nullptr);
  EXPECT_EQ(UnneededStages(raw.m), kConstraint);
}

// tuna_appendix.xml with `option` (children of <option>) as MJCF text.
std::string AppendixXml(const std::string& option = "") {
  std::ifstream in(ModelPath("tuna_appendix.xml"));
  std::string xml((std::istreambuf_iterator<char>(in)),
                  std::istreambuf_iterator<char>());
  const auto at = xml.find("viscosity=\"0\"/>");
  EXPECT_NE(at, std::string::npos);
  xml.replace(at, std::strlen("viscosity=\"0\"/>"),
              "viscosity=\"0\">" + option + "</option>");
  return xml;
}

TEST(Stages, BothOffByTheModelIsRefusedWithFinwingPlugins) {
  const std::string xml =
      AppendixXml(R"(<flag spring="disable" damper="disable"/>)");
  try {
    Simulation::FromXml(xml, "both_off.xml", FINWING_MODELS_DIR);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    for (const char* word :
         {"both_off.xml", "spring", "damper", "finwing's plugins"}) {
      EXPECT_NE(what.find(word), std::string::npos) << what;
    }
  }
  // One of them off is the model's choice, and finwing adds nothing to it.
  const auto sim =
      Simulation::FromXml(AppendixXml(R"(<flag spring="disable"/>)"),
                          "spring_off.xml", FINWING_MODELS_DIR);
  EXPECT_EQ(sim->model()->opt.disableflags, kConstraint | kSpring);
  for (int i = 0; i < 10; ++i) sim->Step();
}

TEST(Stages, BothSwitchedOffAfterTheLoadStopsTheStep) {
  auto sim = Simulation::Load(ModelPath("tuna_appendix.xml"));
  sim->Step();
  sim->mutable_model()->opt.disableflags |= kSpring | kDamper;
  try {
    sim->Step();
    FAIL() << "stepped";
  } catch (const SimulationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("spring"), std::string::npos) << what;
    EXPECT_NE(what.find("tuna_appendix.xml"), std::string::npos) << what;
  }
}

TEST(Stages, BothOffWithoutFinwingPluginsLoads) {
  const auto sim = Simulation::FromXml(
      Links("", kNoContact, "", R"(<flag spring="disable" damper="disable"/>)"),
      "plain.xml");
  EXPECT_EQ(sim->model()->opt.disableflags, kConstraint | kSpring | kDamper);
  sim->Step();
}

// The App. D.2 fish (added mass and downwash on) at 40 Hz, 55 deg with the
// time step of finwing run's policy (202 steps a period), started on its
// path at 0.3 m/s; `stages` false turns the skipped stages back on.
std::unique_ptr<Simulation> AppendixFish(bool stages, Integrator integrator,
                                         Stepper stepper) {
  auto sim = Simulation::Load(ModelPath("tuna_appendix.xml"));
  EXPECT_EQ(sim->plugins().All<AddedMassPlugin>().size(), 1u);
  EXPECT_EQ(sim->plugins().All<DownwashPlugin>().size(), 1u);
  EXPECT_EQ(sim->model()->opt.disableflags, kConstraint | kDamper);
  if (!stages) sim->mutable_model()->opt.disableflags = 0;
  sim->set_integrator(integrator);
  sim->set_stepper(stepper);
  sim->set_timestep(1.0 / (40 * 202));
  auto* servo = sim->plugins().All<GaitServoPlugin>()[0];
  servo->SetGait({{"omega_hz", "40"}, {"amp_deg", "55"}}, "test");
  servo->SetStateOnPath(sim->model(), sim->data());
  sim->data()->qvel[0] = 0.3;
  return sim;
}

// Every number of the state and the step's forces, bit for bit.
void ExpectSameStep(const Simulation& a, const Simulation& b, int step) {
  const mjModel* m = a.model();
  const mjData* da = a.data();
  const mjData* db = b.data();
  ASSERT_EQ(da->time, db->time) << "step " << step;
  for (int i = 0; i < m->nq; ++i) {
    ASSERT_EQ(da->qpos[i], db->qpos[i]) << "step " << step << " qpos " << i;
  }
  for (int i = 0; i < m->nv; ++i) {
    ASSERT_EQ(da->qvel[i], db->qvel[i]) << "step " << step << " qvel " << i;
    ASSERT_EQ(da->qacc[i], db->qacc[i]) << "step " << step << " qacc " << i;
    ASSERT_EQ(da->qfrc_passive[i], db->qfrc_passive[i])
        << "step " << step << " qfrc_passive " << i;
  }
  for (int i = 0; i < m->nu; ++i) {
    ASSERT_EQ(da->actuator_force[i], db->actuator_force[i])
        << "step " << step << " actuator " << i;
  }
}

class SameMotion
    : public ::testing::TestWithParam<std::tuple<Integrator, Stepper>> {};

TEST_P(SameMotion, WithTheStagesOffAndWithoutTheStepSensors) {
  const auto [integrator, stepper] = GetParam();
  auto all = AppendixFish(false, integrator, stepper);
  auto skipped = AppendixFish(true, integrator, stepper);
  auto no_sensors = AppendixFish(true, integrator, stepper);
  no_sensors->set_step_sensors(false);
  for (int i = 0; i < 2000; ++i) {
    all->Step();
    skipped->Step();
    no_sensors->Step();
    ASSERT_NO_FATAL_FAILURE(ExpectSameStep(*all, *skipped, i));
    ASSERT_NO_FATAL_FAILURE(ExpectSameStep(*all, *no_sensors, i));
  }
  EXPECT_GT(all->data()->qpos[0], 0.05);  // it swims
  // The sensors of the last step's start, and none without them.
  const mjModel* m = all->model();
  const int nose = mj_name2id(m, mjOBJ_SENSOR, "nose_pos");
  ASSERT_GE(nose, 0);
  const int adr = m->sensor_adr[nose];
  EXPECT_EQ(all->data()->sensordata[adr], skipped->data()->sensordata[adr]);
  EXPECT_GT(all->data()->sensordata[adr], 0.0);
  EXPECT_EQ(no_sensors->data()->sensordata[adr], 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    Steppers, SameMotion,
    ::testing::Values(std::make_tuple(Integrator::kRK4, Stepper::kMuJoCo),
                      std::make_tuple(Integrator::kEuler, Stepper::kMuJoCo),
                      std::make_tuple(Integrator::kRK4, Stepper::kHooked)),
    [](const auto& info) {
      const bool rk4 = std::get<0>(info.param) == Integrator::kRK4;
      const bool hooked = std::get<1>(info.param) == Stepper::kHooked;
      return std::string(rk4 ? "RK4" : "Euler") + (hooked ? "Hooked" : "");
    });

}  // namespace
}  // namespace finwing
