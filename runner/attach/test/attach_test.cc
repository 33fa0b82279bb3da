// finwing_attach: chords measured from capsules, boxes and a fin's mesh, the
// buoyancy volume and centre, the foil sensors under plain mj_step, and the
// refusals of bad bodies and keys.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "assets/measure.h"
#include "assets/mesh_io.h"
#include "plugins/config/config.h"
#include "plugins/foil/foil_plugin.h"
#include "plugins/foil_sensor/foil_sensor_plugin.h"
#include "plugins/host/plugin_set.h"
#include "plugins/host/simulation.h"
#include "runner/attach/attach.h"
#include "runner/attach/geometry.h"

namespace finwing::attach {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(AttachGeometry, CapsuleChordIsItsLengthTipToTip) {
  Geom g{"seg", Shape::kCapsule, {0.1, 0.5, 0}};
  g.p_BG = {-0.5, 0, 0};
  // The capsule's axis along -x of the body, as fromto="0 0 0 -1 0 0".
  g.R_BG << 0, 0, -1, 0, 1, 0, 1, 0, 0;
  const FoilFrame f = MeasureFoilFrame(g, {1, 0, 0}, {0, 0, 1}, {}, {}, "b");
  EXPECT_NEAR(f.chord, 1.2, 1e-12);
  EXPECT_NEAR(f.span, 0.2, 1e-12);
  // Leading edge at x = 0.1, quarter chord 0.3 behind it.
  EXPECT_TRUE(f.p_BQ.isApprox(Eigen::Vector3d(-0.2, 0, 0)));
  EXPECT_TRUE(f.R_BF.col(1).isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(LongAxisAcross_B(g, {0, 0, 1})
                  ->cwiseAbs()
                  .isApprox(Eigen::Vector3d(1, 0, 0)));
  // A capsule along the span is round about it: no chord direction.
  EXPECT_FALSE(LongAxisAcross_B(g, {1, 0, 0}));
  // Oblique to the span: its axis made perpendicular to it, (1, 0, -1)/√2.
  const Eigen::Vector3d e3 = Eigen::Vector3d(1, 0, 1).normalized();
  const Eigen::Vector3d across = *LongAxisAcross_B(g, e3);
  EXPECT_NEAR(std::abs(across.dot(Eigen::Vector3d(1, 0, -1))), std::sqrt(2),
              1e-12);
  EXPECT_NEAR(Volume(g), kPi * 0.01 * (1.0 + 0.4 / 3), 1e-12);
}

TEST(AttachGeometry, BoxChordAlongItsLongestSideAcrossTheSpan) {
  const Geom g{"plate", Shape::kBox, {0.001, 0.05, 0.01}};
  const Eigen::Vector3d b1 = -*LongAxisAcross_B(g, {0, 0, 1});
  EXPECT_TRUE(b1.cwiseAbs().isApprox(Eigen::Vector3d(0, 1, 0)));
  // Spanning along its longest side, the chord is the next longest.
  EXPECT_TRUE(LongAxisAcross_B(g, {0, 1, 0})
                  ->cwiseAbs()
                  .isApprox(Eigen::Vector3d(0, 0, 1)));
  const FoilFrame f = MeasureFoilFrame(g, {0, -1, 0}, {0, 0, 1}, {}, {}, "b");
  EXPECT_NEAR(f.chord, 0.1, 1e-12);
  EXPECT_NEAR(f.span, 0.02, 1e-12);
  EXPECT_NEAR(f.p_BQ.y(), -0.025, 1e-12);
  EXPECT_NEAR(Volume(g), 8 * 0.001 * 0.05 * 0.01, 1e-15);
  // A given chord keeps the leading edge where it is.
  EXPECT_NEAR(MeasureFoilFrame(g, {0, -1, 0}, {0, 0, 1}, 0.2, {}, "b").p_BQ.y(),
              -0.05 + 0.05, 1e-12);
}

TEST(AttachGeometry, RefusesADegenerateChord) {
  const Geom g{"sheet", Shape::kBox, {0, 0.05, 0.01}};
  EXPECT_THROW(MeasureFoilFrame(g, {1, 0, 0}, {0, 0, 1}, {}, {}, "b"),
               ConfigError);
}

class AttachModel : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("attach_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    model_ = (dir_ / "m.xml").string();
    std::ofstream(model_) << R"(<mujoco><option density="1000"/><worldbody>
  <body name="a"><joint name="x" type="slide" axis="1 0 0"/>
    <joint name="r" type="hinge" axis="0 0 1"/>
    <geom type="capsule" fromto="0 0 0 -1 0 0" size="0.1"/>
    <geom type="sphere" pos="0.5 0 0" size="0.1"/>
    <body name="b" pos="-1 0 0"><joint name="h" axis="0 0 1"/>
      <geom type="box" size="0.4 0.02 0.1" pos="-0.4 0 0"/></body>
    <body name="empty" pos="1 0 0"/>
  </body></worldbody>
  <actuator><motor joint="h" gear="9"/></actuator></mujoco>)";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  AttachSpec Spec(const std::string& text) {
    return ParseAttachSpec(toml::parse(text), "spec.toml");
  }
  // Foils on every body, the gait servo on h.
  static constexpr const char* kFoilsAndGait = R"(forward = [1, 0, 0]
[foils]
bodies = "all"
cl = 1
cd = 2
[gait]
joints = ["h"]
omega_hz = 1
amp_deg = 20
)";
  std::filesystem::path dir_;
  std::string model_;
};

TEST_F(AttachModel, MeasuresEveryFoilAndReplacesTheActuator) {
  const AttachResult r = Attach(model_, Spec(std::string(kFoilsAndGait) +
                                             "[buoyancy]\nbodies = [\"b\"]\n"));
  ASSERT_EQ(r.foils.size(), 2u);
  EXPECT_EQ(r.foils[0].body, "a");  // upstream first
  EXPECT_NEAR(r.foils[0].frame.chord, 1.2, 1e-12);
  EXPECT_NEAR(r.foils[1].frame.chord, 0.8, 1e-12);
  EXPECT_NEAR(r.foils[1].frame.span, 0.2, 1e-12);
  EXPECT_EQ(r.removed_actuators.size(), 1u);
  EXPECT_EQ(r.mujoco_density, 1000);
  ASSERT_EQ(r.buoyancy.size(), 1u);
  EXPECT_NEAR(r.buoyancy[0].volume, 0.8 * 0.04 * 0.2, 1e-12);
  EXPECT_TRUE(r.buoyancy[0].cob_B.isApprox(Eigen::Vector3d(-0.4, 0, 0)));
  // Measured numbers in their shortest text, not MuJoCo's six digits.
  EXPECT_NE(r.xml.find(R"(<config key="chord" value="1.2"/>)"),
            std::string::npos);
  EXPECT_NE(r.xml.find(R"(<site name="a_foil_qc" pos="-0.2 0 0" )"
                       R"(xyaxes="1 0 0 0 1 0")"),
            std::string::npos)
      << r.xml;
  EXPECT_NE(r.xml.find(R"(<config key="cob" value="-0.4,0,0"/>)"),
            std::string::npos);
  EXPECT_NE(r.xml.find("finwing.gait_servo"), std::string::npos);
  EXPECT_EQ(r.xml.find("density=\"1000\""), std::string::npos);
}

TEST_F(AttachModel, MeasuresAFinMeshAsFinwingAssetsDoes) {
  // tuna_fin.obj in the foil convention: x chord (leading edge at +x), y
  // thickness, z span, its longest side: the chord is the longest side
  // across the hinge's axis. Beside the model, so the output needs absolute
  // asset folders to load from anywhere.
  const std::filesystem::path obj =
      std::filesystem::path(FINWING_MODELS_DIR) / "meshes" / "tuna_fin.obj";
  std::filesystem::create_directories(dir_ / "meshes");
  std::filesystem::copy_file(obj, dir_ / "meshes" / "fin.obj");
  const std::string model = (dir_ / "fin.xml").string();
  std::ofstream(model) << R"(<mujoco><compiler meshdir="meshes"/>
  <asset><mesh name="fin" file="fin.obj"/></asset>
  <worldbody><body name="fin" pos="0.3 0 0">
    <joint name="h" type="hinge" axis="0 0 1"/>
    <geom type="mesh" mesh="fin"/>
  </body></worldbody></mujoco>)";
  const AttachResult r = Attach(model, Spec(R"(forward = [1, 0, 0]
[foils]
bodies = ["fin"]
cl = 1
cd = 2
)"));
  const assets::FoilGeometry expected =
      assets::MeasureFoil(assets::ReadMesh(obj.string()), {}, "tuna_fin.obj");
  ASSERT_EQ(r.foils.size(), 1u);
  const FoilFrame& f = r.foils[0].frame;
  // MuJoCo keeps the vertices as floats, recentred on the mesh's centroid.
  EXPECT_NEAR(f.chord, expected.mean_chord, 1e-6 * expected.mean_chord);
  EXPECT_NEAR(f.span, expected.span, 1e-6 * expected.span);
  EXPECT_LT((f.p_BQ - expected.quarter_chord).norm(), 1e-6);
  EXPECT_TRUE(f.R_BF.isApprox(Eigen::Matrix3d::Identity(), 1e-6));

  // The output loads from another folder; its site is the measured one.
  auto sim = Simulation::FromXml(r.xml, "out.xml");
  const mjModel* m = sim->model();
  const int site = mj_name2id(m, mjOBJ_SITE, "fin_foil_qc");
  ASSERT_GE(site, 0);
  EXPECT_LT((Eigen::Map<const Eigen::Vector3d>(m->site_pos + 3 * site) - f.p_BQ)
                .norm(),
            1e-12);
}

TEST_F(AttachModel, AddsAFoilSensorPerFoilThatReadsTheFoilsLoad) {
  const AttachResult r = Attach(model_, Spec(kFoilsAndGait));
  ASSERT_EQ(r.foils.size(), 2u);
  const std::string out = (dir_ / "out.xml").string();
  std::ofstream(out) << r.xml;
  // Plain MuJoCo, every stage on.
  char error[512] = "";
  std::unique_ptr<mjModel, decltype(&mj_deleteModel)> m(
      mj_loadXML(out.c_str(), nullptr, error, sizeof(error)), &mj_deleteModel);
  ASSERT_TRUE(m) << error;
  std::unique_ptr<mjData, decltype(&mj_deleteData)> d(mj_makeData(m.get()),
                                                      &mj_deleteData);
  ASSERT_EQ(m->nsensor, 2);
  std::vector<const FoilPlugin*> foils;
  for (int k = 0; k < m->nsensor; ++k) {
    EXPECT_EQ(m->sensor_type[k], mjSENS_PLUGIN);
    EXPECT_EQ(m->sensor_dim[k], 16);
    EXPECT_EQ(mj_id2name(m.get(), mjOBJ_SENSOR, k), r.foils[k].sensor);
    EXPECT_EQ(r.foils[k].sensor, r.foils[k].body + "_foil_forces");
    foils.push_back(
        PluginSet::Of(m.get(), d.get())->Find<FoilPlugin>(r.foils[k].instance));
    ASSERT_TRUE(foils.back());
  }
  double largest_lift = 0;
  for (int step = 0; step < 500; ++step) {
    // mj_step evaluates the sensors at the state it steps from.
    mj_step(m.get(), d.get());
    for (int k = 0; k < m->nsensor; ++k) {
      const mjtNum* v = d->sensordata + m->sensor_adr[k];
      const FoilPlugin::State& s = foils[k]->state();
      for (int i = 0; i < 3; ++i) {
        ASSERT_EQ(v[FoilSensorPlugin::kLift + i], s.lift[i]) << step;
        ASSERT_EQ(v[FoilSensorPlugin::kDrag + i], s.drag[i]) << step;
      }
      const Eigen::Vector3d lift(v[0], v[1], v[2]);
      ASSERT_NEAR(lift.dot(s.v_rel), 0, 1e-9 * lift.norm() * s.v_rel.norm())
          << step;
      largest_lift = std::max(largest_lift, lift.norm());
    }
  }
  EXPECT_GT(largest_lift, 1e-3);

  const AttachResult without = Attach(model_, Spec(R"(forward = [1, 0, 0]
[foils]
bodies = "all"
sensors = false
cl = 1
cd = 2
)"));
  EXPECT_EQ(without.xml.find("finwing.foil_sensor"), std::string::npos);
  EXPECT_EQ(without.xml.find("<sensor"), std::string::npos);
  EXPECT_TRUE(without.foils[0].sensor.empty());
}

void ExpectRefusal(const std::function<void()>& f,
                   const std::vector<std::string>& texts) {
  try {
    f();
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    for (const auto& t : texts)
      EXPECT_NE(std::string(e.what()).find(t), std::string::npos) << e.what();
  }
}

TEST_F(AttachModel, RefusesBadBodiesJointsAndValues) {
  ExpectRefusal([&] { Attach(model_, Spec("[foils]\nbodies = [\"tail\"]")); },
                {"m.xml", "tail"});
  ExpectRefusal([&] { Attach(model_, Spec("[foils]\nbodies = [\"empty\"]")); },
                {"m.xml", "body 'empty'", "no geom"});
  ExpectRefusal(
      [&] { Attach(model_, Spec("[gait]\njoints = [\"q\"]\nomega_hz = 1")); },
      {"m.xml", "joint name=\"q\""});
  ExpectRefusal(
      [&] {
        Attach(model_, Spec("[gait]\njoints = [\"h\"]\nomega_hz = 1\n"
                            "actuators = \"refuse\""));
      },
      {"joint 'h' has an actuator"});
  ExpectRefusal([&] { Spec("[foils]\nbodies = \"all\"\ncl = -1"); },
                {"spec.toml", "foils.cl", "[0, 100]"});
  ExpectRefusal([&] { Spec("[foils]\nbodies = \"all\"\nchord = nan"); },
                {"foils.chord", "(0, inf) m"});
  ExpectRefusal([&] { Spec("[foils]\nbodies = \"all\"\nsensors = 1"); },
                {"foils.sensors", "true or false"});
  ExpectRefusal(
      [&] {
        Spec(
            "[buoyancy]\nbodies = [\"b\"]\n[buoyancy.b]\n"
            "volume = -1");
      },
      {"buoyancy.b.volume"});
}

}  // namespace
}  // namespace finwing::attach
