// The model files of finwing model: stdout or a file, a fish's meshes
// beside it, and nothing left behind by a request that fails.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "models/files/fish_model_file.h"
#include "models/files/ornithopter_model_file.h"
#include "plugins/config/config.h"
#include "tests/temp_dir.h"

namespace finwing {
namespace {

using ModelFileTest = test::TempDirTest;

TEST_F(ModelFileTest, FishWithoutFileGoesToStdout) {
  const mjcf::WrittenModel model = fish::WriteFishModel({});
  EXPECT_NE(model.text.find("<mujoco"), std::string::npos);
  EXPECT_EQ(model.report, "");
}

TEST_F(ModelFileTest, FishFileHasItsMeshesBeside) {
  fish::FishModelRequest request;
  request.out = dir_ + "/fish.xml";
  const mjcf::WrittenModel model = fish::WriteFishModel(request);
  EXPECT_EQ(model.text, "");
  EXPECT_EQ(model.report.rfind("wrote " + request.out + " (L = ", 0), 0u)
      << model.report;
  EXPECT_TRUE(std::filesystem::exists(dir_ + "/meshes/text_body.obj"));
  EXPECT_TRUE(std::filesystem::exists(dir_ + "/meshes/text_fin.obj"));
  EXPECT_EQ(Files(), 3);
  request.meshes = false;
  request.out = dir_ + "/plain.xml";
  fish::WriteFishModel(request);
  EXPECT_EQ(Files(), 4);
}

TEST_F(ModelFileTest, FishThatDoesNotLoadWritesNothing) {
  fish::FishModelRequest request;
  request.gait = {"omega_hz=-1"};
  request.out = dir_ + "/sub/fish.xml";
  EXPECT_ANY_THROW(fish::WriteFishModel(request));
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/sub"));
}

TEST_F(ModelFileTest, OrnithopterAlphaRangeIsMinMax) {
  ornithopter::OrnithopterModelRequest request;
  try {
    ornithopter::OrnithopterModelKeys().Read({{"alpha_range_deg", "-10,0,10"}},
                                             &request);
    FAIL() << "three values taken";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "ornithopter: key 'alpha_range_deg': expected min,max [deg], "
                 "got '-10,0,10'");
  }
  request.design.alpha_range_deg = {40, -10};
  try {
    ornithopter::WriteOrnithopterModel(request);
    FAIL() << "min > max taken";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "ornithopter: key 'alpha_range_deg': expected min,max with "
                 "-90 <= min < max <= 90");
  }
  request.design.alpha_range_deg = {-10, 40};
  request.out = dir_ + "/ornithopter.xml";
  const mjcf::WrittenModel model = ornithopter::WriteOrnithopterModel(request);
  EXPECT_EQ(model.report.rfind("wrote " + request.out + " (S = ", 0), 0u)
      << model.report;
  EXPECT_EQ(Files(), 1);
}

}  // namespace
}  // namespace finwing
