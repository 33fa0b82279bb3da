// Bad configuration fails to load with one message naming the file, the
// element and the key; never a crash, never a silent default.
#include <gtest/gtest.h>

#include <map>
#include <numbers>
#include <string>

#include "plugins/gait/gait.h"
#include "plugins/host/simulation.h"
#include "tests/test_models.h"

namespace finwing {
namespace {

std::string LoadError(const std::string& xml) {
  try {
    Simulation::FromXml(xml, "bad.xml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

void ExpectError(const std::string& foil, const std::vector<std::string>& parts,
                 const std::string& medium = "density=1000",
                 const std::string& extra = "",
                 const std::string& option = "") {
  const std::string msg =
      LoadError(test::OneFoilModel("xyz", foil, medium, extra, option));
  ASSERT_FALSE(msg.empty()) << "accepted: " << foil;
  EXPECT_NE(msg.find("bad.xml"), std::string::npos) << msg;
  for (const auto& p : parts) {
    EXPECT_NE(msg.find(p), std::string::npos) << msg << "\n  lacks: " << p;
  }
}

TEST(BadInput, MissingSite) {
  ExpectError("site=nope chord=0.1 cl=1 cd=1",
              {"finwing.foil instance 'wing'", "'site'", "nope"});
  ExpectError("chord=0.1 cl=1 cd=1", {"'site'", "missing"});
}

TEST(BadInput, UnknownKey) {
  // MuJoCo's compiler refuses a key the plugin does not declare.
  ExpectError("site=wing_qc chord=0.1 cl=1 cd=1 colour=red",
              {"unrecognized attribute 'plugin:colour'", "finwing.foil"});
}

TEST(BadInput, NonPositiveChordOrSpan) {
  ExpectError("site=wing_qc chord=-0.1 cl=1 cd=1",
              {"'chord'", "(0, inf)", "-0.1"});
  ExpectError("site=wing_qc chord=0 cl=1 cd=1", {"'chord'", "(0, inf)"});
  ExpectError("site=wing_qc chord=0.1 span=0 cl=1 cd=1", {"'span'"});
  ExpectError("site=wing_qc chord=0.1 span=-2 cl=1 cd=1", {"'span'"});
}

TEST(BadInput, NanInfinityOrText) {
  ExpectError("site=wing_qc chord=nan cl=1 cd=1", {"'chord'", "nan"});
  ExpectError("site=wing_qc chord=0.1 cl=inf cd=1", {"'cl'", "inf"});
  ExpectError("site=wing_qc chord=0.1 cl=one cd=1", {"'cl'", "one"});
  ExpectError("site=wing_qc chord=0.1m cl=1 cd=1", {"'chord'", "0.1m"});
  ExpectError("site=wing_qc chord=0.1 cl=1 cd=1",
              {"'density'", "finwing.medium instance 'medium'"}, "density=NaN");
  ExpectError("site=wing_qc chord=0.1 cl=1 cd=1", {"'velocity'"},
              "density=1000 velocity=1,2");
}

TEST(BadInput, MalformedConfiguration) {
  // A <config> without a value, the same key twice in one instance
  // (MuJoCo's own checks).
  ExpectError("site=wing_qc chord 0.1",
              {"required attribute missing: 'value'"});
  ExpectError("site=wing_qc chord=0.1 chord=0.2 cl=1 cd=1",
              {"duplicate config key", "chord"});
  ExpectError("site=wing_qc chord=0.1 cl=1 cd=1 law=magic",
              {"'law'", "allen", "magic"});
  ExpectError("site=wing_qc chord=0.1 law=dickinson cl=1",
              {"'cl'", "does not apply"});
}

TEST(BadInput, DuplicatedInstanceName) {
  // The same instance name in two plugins, and twice in one plugin
  // (MuJoCo's own check).
  ExpectError("site=wing_qc chord=0.1 cl=1 cd=1", {"repeated name 'wing'"},
              "density=1000", test::Plugin("added_mass", "wing", "foils=wing"));
  ExpectError("site=wing_qc chord=0.1 cl=1 cd=1", {"repeated name 'wing'"},
              "density=1000", test::Plugin("foil", "wing", "site=wing_qc"));
}

TEST(BadInput, FoilListsNameEachFoilOnce) {
  // The `foils` of added mass and downwash: finwing.foil instances, each
  // once (FindFoils).
  const std::string wing = "site=wing_qc chord=0.1 cl=1 cd=1";
  ExpectError(
      wing,
      {"finwing.added_mass instance 'am'", "'foils'", "'wing' is listed twice"},
      "density=1000", test::Plugin("added_mass", "am", "foils=wing,wing"));
  ExpectError(wing, {"'foils'", "'fin' is not a finwing.foil instance"},
              "density=1000", test::Plugin("downwash", "dw", "foils=wing,fin"));
  ExpectError(wing, {"'foils'", "'medium' is not a finwing.foil instance"},
              "density=1000", test::Plugin("added_mass", "am", "foils=medium"));
}

// The one-foil model with two instances `a` and `b` of finwing.`cls`, each
// configured by `data`.
std::string TwoInstancesError(const std::string& cls, const std::string& a,
                              const std::string& b, const std::string& data) {
  const auto instance = [&](const std::string& name) {
    return "<instance name=\"" + name + "\">" + test::Config(data) +
           "</instance>";
  };
  const std::string instances = "<plugin plugin=\"finwing." + cls + "\">" +
                                instance(a) + instance(b) + "</plugin>";
  return LoadError(test::OneFoilModel("xyz", "site=wing_qc chord=0.1 cl=1 cd=1",
                                      "density=1000", instances));
}

TEST(BadInput, InstancesOfOneClassShareNoFoilOrSite) {
  // A second added mass would count the foil's added mass twice, a second
  // downwash replace the first's; two foils on a site count its force twice.
  EXPECT_EQ(TwoInstancesError("added_mass", "am", "am2", "foils=wing"),
            "bad.xml: finwing.added_mass instances 'am' and 'am2' both act on "
            "foil 'wing': its added mass would count twice; list each foil "
            "in one instance");
  EXPECT_EQ(TwoInstancesError("downwash", "dw", "dw2", "foils=wing"),
            "bad.xml: finwing.downwash instances 'dw' and 'dw2' both act on "
            "foil 'wing': each would replace the other's downwash on it; "
            "list the foils of one wake in one instance");
  EXPECT_EQ(
      LoadError(test::OneFoilModel(
          "xyz", "site=wing_qc chord=0.1 cl=1 cd=1", "density=1000",
          test::Plugin("foil", "wing2", "site=wing_qc chord=0.1 cl=1 cd=1"))),
      "bad.xml: finwing.foil instances 'wing' and 'wing2' both sit on "
      "site 'wing_qc': its force would count twice; give each foil a "
      "site of its own");
}

TEST(BadInput, RepeatedFoilIsNamedBeforeItsPerFoilLists) {
  // c_gamma has one value per distinct foil: the repeat is the error.
  EXPECT_EQ(LoadError(test::OneFoilModel(
                "xyz", "site=wing_qc chord=0.1 cl=1 cd=1", "density=1000",
                test::Plugin("downwash", "dw", "foils=wing,wing c_gamma=1"))),
            "bad.xml: finwing.downwash instance 'dw': key 'foils': 'wing' is "
            "listed twice");
}

TEST(BadInput, UnknownKeyOfAFinwingPluginGetsNoWrongHint) {
  // MuJoCo's message names the plugin; the hint is for unregistered ones.
  const std::string msg = LoadError(
      test::OneFoilModel("xyz", "site=wing_qc chord=0.1 cl=1 cd=1 foo=1"));
  EXPECT_NE(msg.find("unrecognized attribute 'plugin:foo'"), std::string::npos)
      << msg;
  EXPECT_EQ(msg.find("is not one of finwing's plugins"), std::string::npos)
      << msg;
  const std::string unknown = LoadError(
      test::OneFoilModel("xyz", "site=wing_qc chord=0.1 cl=1 cd=1",
                         "density=1000", test::Plugin("rudder", "r", "x=1")));
  EXPECT_NE(unknown.find("'finwing.rudder' is not one of finwing's plugins"),
            std::string::npos)
      << unknown;
}

TEST(BadInput, GaitGivesBothUnitsOnlyWithinOneSource) {
  // A gait set at run time replaces the model's rate, amplitude and mean in
  // whichever unit the model gave them.
  using Keys = std::map<std::string, std::string>;
  const Keys model = {
      {"omega_rad_s", "6.5"}, {"amp", "0.5"}, {"mean_deg", "5"}};
  const Keys merged =
      gait::MergeGaitKeys(model, {{"omega_hz", "3"}, {"amp_deg", "20"}});
  EXPECT_EQ(merged,
            (Keys{{"omega_hz", "3"}, {"amp_deg", "20"}, {"mean_deg", "5"}}));
  const gait::GaitLayout layout{{true}, false};
  Config config("--gait", merged);
  EXPECT_DOUBLE_EQ(gait::ParseGait(config, layout).omega,
                   2 * std::numbers::pi * 3);
  // Both units in one source are still refused.
  Config both("--gait", gait::MergeGaitKeys(
                            model, {{"omega_hz", "3"}, {"omega_rad_s", "6"}}));
  try {
    gait::ParseGait(both, layout);
    FAIL() << "accepted both units";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--gait: key 'omega_rad_s': give either 'omega_hz' or "
              "'omega_rad_s', not both");
  }
}

TEST(BadInput, UnknownPluginAndMissingMedium) {
  ExpectError("site=wing_qc chord=0.1 cl=1 cd=1",
              {"finwing.rudder", "not found"}, "density=1000",
              test::Plugin("rudder", "r", "x=1"));
  const std::string no_medium =
      "<mujoco><extension>" +
      test::Plugin("foil", "wing", "site=s chord=0.1 cl=1 cd=1") +
      R"(</extension><worldbody><body><joint type="slide"/><geom size="0.1"/>
    <site name="s"/></body></worldbody></mujoco>)";
  const std::string msg = LoadError(no_medium);
  EXPECT_NE(msg.find("finwing.medium"), std::string::npos) << msg;
}

TEST(BadInput, MujocoFluidModelAlsoOn) {
  ExpectError("site=wing_qc chord=0.1 cl=1 cd=1", {"density", "viscosity"},
              "density=1000", "", R"(density="1.2")");
  ExpectError("site=wing_qc chord=0.1 cl=1 cd=1", {"allow_mujoco_fluid"},
              "density=1000", "", R"(viscosity="1e-5")");
  // Asked for explicitly: accepted.
  EXPECT_EQ(
      LoadError(test::OneFoilModel("xyz", "site=wing_qc chord=0.1 cl=1 cd=1",
                                   "density=1000 allow_mujoco_fluid=true", "",
                                   R"(density="1.2")")),
      "");
}

TEST(BadInput, MalformedXmlAndMissingFile) {
  EXPECT_NE(LoadError("<mujoco><worldbody><body></mujoco>").find("bad.xml"),
            std::string::npos);
  try {
    Simulation::Load("/nonexistent/model.xml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/model.xml: cannot read the file: no such file");
  }
}

}  // namespace
}  // namespace finwing
