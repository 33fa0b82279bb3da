// The MJCF pieces the model writers share (models/generator/mjcf_common.h)
// and the shape of the generated files: the plugin-library comment right
// above <extension>, the instances in finwing's order, plugin actuators and
// comments without "--".
#include "models/generator/mjcf_common.h"

#include <gtest/gtest.h>

#include <string>

#include "models/generator/fish_generator.h"
#include "models/generator/morphology.h"
#include "models/generator/ornithopter_generator.h"
#include "plugins/config/config.h"

namespace finwing::mjcf {
namespace {

// Every comment of `xml` (between "<!--" and "-->") is free of "--".
void ExpectCommentsWithoutDoubleDash(const std::string& xml) {
  size_t pos = 0;
  while ((pos = xml.find("<!--", pos)) != std::string::npos) {
    const size_t end = xml.find("-->", pos + 4);
    ASSERT_NE(end, std::string::npos);
    const std::string body = xml.substr(pos + 4, end - pos - 4);
    EXPECT_EQ(body.find("--"), std::string::npos) << body;
    EXPECT_NE(body.back(), '-') << body;
    pos = end + 3;
  }
}

TEST(MjcfCommon, CommentTextHasNoDoubleDash) {
  EXPECT_EQ(CommentText("finwing model fish --preset text"),
            "finwing model fish, preset text");
  EXPECT_EQ(CommentText("a --set x=1 --no-downwash"),
            "a, set x=1, no-downwash");
  EXPECT_EQ(CommentText("x---y -"), "x-y - ");
  EXPECT_EQ(CommentText("plain text"), "plain text");
}

TEST(MjcfCommon, ExtensionGroupsInstancesInFinwingsOrder) {
  const std::string ext = Extension({{kGaitServo, "gait", {{"omega_hz", "1"}}},
                                     {kFoil, "a", {{"site", "a&b"}}},
                                     {kMedium, "medium", {{"density", "1"}}},
                                     {kFoil, "b", {}}});
  const size_t comment = ext.find("<!-- This model uses finwing's engine");
  const size_t extension = ext.find("  <extension>\n");
  const size_t medium = ext.find("<plugin plugin=\"finwing.medium\">");
  const size_t foil = ext.find("<plugin plugin=\"finwing.foil\">");
  const size_t servo = ext.find("<plugin plugin=\"finwing.gait_servo\">");
  ASSERT_NE(comment, std::string::npos);
  EXPECT_EQ(comment, 2u);
  EXPECT_LT(comment, extension);
  EXPECT_LT(extension, medium);
  EXPECT_LT(medium, foil);
  EXPECT_LT(foil, servo);
  // One <plugin> per plugin, its instances in their order.
  EXPECT_EQ(ext.find("<plugin plugin=\"finwing.foil\">", foil + 1),
            std::string::npos);
  EXPECT_LT(ext.find("<instance name=\"a\">"),
            ext.find("<instance name=\"b\">"));
  EXPECT_NE(ext.find("        <config key=\"site\" value=\"a&amp;b\"/>\n"),
            std::string::npos)
      << ext;
  EXPECT_NE(ext.find("mj_loadPluginLibrary"), std::string::npos);
  EXPECT_NE(ext.find("libfinwing.so"), std::string::npos);
  EXPECT_EQ(Extension({}), "");
  ExpectCommentsWithoutDoubleDash(ext);
}

TEST(MjcfCommon, PluginActuatorAndConfigPairs) {
  EXPECT_EQ(
      PluginActuator("ped1", "ped1", kGaitServo, "gait"),
      "<plugin name=\"ped1\" joint=\"ped1\" plugin=\"finwing.gait_servo\" "
      "instance=\"gait\"/>");
  EXPECT_EQ(PluginActuator("c", "cart", kVibration, "v", 2),
            "<plugin name=\"c\" joint=\"cart\" gear=\"2\" "
            "plugin=\"finwing.vibration\" instance=\"v\"/>");
  const ConfigPairs pairs = ParseConfig(" omega_hz=15  amp_deg=30 e=", "gait");
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs[0], (std::pair<std::string, std::string>{"omega_hz", "15"}));
  EXPECT_EQ(pairs[2].second, "");
  EXPECT_THROW(ParseConfig("omega_hz 15", "gait"), ConfigError);
}

TEST(MjcfCommon, GeneratedModelsCarryTheCommentAboveTheirExtension) {
  fish::FishModelOptions o;
  o.comment = "finwing model fish --preset text --no-downwash";
  const std::string fish = fish::FishMjcf(*fish::Preset("text"), o);
  ornithopter::OrnithopterDesign d;
  d.comment = "finwing model ornithopter --span 0.3";
  const std::string bird = ornithopter::OrnithopterMjcf(d);
  for (const std::string& xml : {fish, bird}) {
    const size_t option = xml.find("  <option ");
    const size_t comment = xml.find("  <!-- This model uses finwing's engine");
    const size_t extension = xml.find("  <extension>");
    ASSERT_NE(extension, std::string::npos);
    EXPECT_LT(option, comment);
    EXPECT_LT(comment, extension);
    // Nothing but the comment between it and <extension>.
    EXPECT_EQ(xml.find("-->\n", comment) + 4, extension);
    EXPECT_LT(extension, xml.find("<custom>"));
    EXPECT_LT(extension, xml.find("<worldbody>"));
    EXPECT_EQ(xml.find("<motor"), std::string::npos);
    EXPECT_EQ(xml.find("\"joints\""), std::string::npos);
    ExpectCommentsWithoutDoubleDash(xml);
  }
  EXPECT_NE(fish.find("<!-- finwing model fish, preset text, no-downwash\n"),
            std::string::npos);
  EXPECT_NE(fish.find("<plugin name=\"fin1\" joint=\"fin1\" "
                      "plugin=\"finwing.gait_servo\" instance=\"gait\"/>"),
            std::string::npos);
  EXPECT_NE(bird.find("<plugin name=\"flap_r\" joint=\"flap_r\" "
                      "plugin=\"finwing.gait_servo\" instance=\"flap\"/>"),
            std::string::npos);
  // The morphology stays metadata in <custom>.
  EXPECT_NE(fish.find("<text name=\"finwing:morphology\""), std::string::npos);
}

}  // namespace
}  // namespace finwing::mjcf
