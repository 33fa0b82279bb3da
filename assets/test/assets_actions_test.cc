// The actions of finwing assets: the line a writer returns, and the
// measurement of a written foil as text and JSON.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "assets/actions.h"
#include "assets/mesh.h"
#include "tests/temp_dir.h"

namespace finwing::assets {
namespace {

using AssetsActionsTest = test::TempDirTest;

TEST_F(AssetsActionsTest, WriterNamesTheFileAndItsMesh) {
  const std::string path = dir_ + "/body.stl";
  const std::string line = WriteFishBodyMesh(0.5, 0.2, {}, path);
  EXPECT_EQ(line.rfind(path + ": ", 0), 0u) << line;
  EXPECT_NE(line.find(" vertices, "), std::string::npos) << line;
  EXPECT_EQ(line.back(), '\n');
  EXPECT_EQ(Files(), 1);
}

TEST_F(AssetsActionsTest, MeasuresAWrittenFoil) {
  const std::string path = dir_ + "/foil.obj";
  WriteFoilMesh(0.1, 0.3, {}, path);
  const nlohmann::json j =
      nlohmann::json::parse(MeasureMeshFile(path, {}, 1, true));
  EXPECT_EQ(j["file"], path);
  EXPECT_NEAR(j["span"].get<double>(), 0.3, 1e-6);  // floats in the file
  EXPECT_NEAR(j["mean_chord"].get<double>(), 0.1, 1e-6);
  const std::string text = MeasureMeshFile(path, {}, 1, false);
  EXPECT_NE(text.find("  foil plugin:    chord=0.1 span=0.3"),
            std::string::npos)
      << text;
}

TEST_F(AssetsActionsTest, ConvertRefusesAnUnknownFormat) {
  const std::string path = dir_ + "/foil.obj";
  WriteFoilMesh(0.1, 0.3, {}, path);
  EXPECT_THROW(ConvertMeshFile(path, dir_ + "/foil.fbx", 1), MeshError);
  EXPECT_EQ(Files(), 1);
}

}  // namespace
}  // namespace finwing::assets
