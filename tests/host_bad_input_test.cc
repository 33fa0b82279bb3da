// Bad configuration fails to load with one message naming the file, the
// element and the key; never a crash, never a silent default.
#include <gtest/gtest.h>

#include <string>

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
    EXPECT_NE(std::string(e.what()).find("/nonexistent/model.xml"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace finwing
