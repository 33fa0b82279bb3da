// Render(): the request of finwing render as one call, its checks in the
// command's order and the line it returns for an image.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/error.h"
#include "render/request.h"
#include "tests/temp_dir.h"

namespace finwing::render {
namespace {

class RenderRequestTest : public test::TempDirTest {
 protected:
  // A still of a bundled model at 160x120 into the test's folder; the
  // model starts as loaded, with no motion of its own.
  RenderRequest Still(const std::string& file) {
    const char* models = std::getenv("FINWING_MODELS");
    RenderRequest r;
    r.model =
        std::string(models ? models : "models") + "/bench_three_foils.xml";
    r.out = dir_ + "/" + file;
    r.size = "160x120";
    r.start_model = [this](Simulation&, double simulated) {
      simulated_ = simulated;
      return 0.0;
    };
    return r;
  }
  std::string Refusal(const RenderRequest& r) {
    try {
      Render(r);
    } catch (const RenderError& e) {
      return e.what();
    }
    return "";
  }
  double simulated_ = -1;
};

TEST_F(RenderRequestTest, StillWritesThePngAndNamesIt) {
  const RenderRequest r = Still("still.png");
  EXPECT_EQ(Render(r), r.out + ": 160x120\n");
  EXPECT_TRUE(std::filesystem::is_regular_file(r.out));
  EXPECT_GT(simulated_, 0);  // a run of at least one instant
}

TEST_F(RenderRequestTest, ModesAreCheckedBeforeTheModelLoads) {
  RenderRequest r = Still("still.png");
  r.montage = 2;
  r.strobe = 2;
  r.model = dir_ + "/no_such.xml";
  EXPECT_EQ(Refusal(r),
            "choose one of --montage, --strobe and --video/--frames");
}

TEST_F(RenderRequestTest, AMontageWithoutPeriodLeavesNoFile) {
  RenderRequest r = Still("montage.png");
  r.montage = 2;
  EXPECT_NE(Refusal(r).find("--montage: the period must be > 0 s"),
            std::string::npos);
  EXPECT_EQ(Files(), 0);
  r.period = 0.1;
  EXPECT_EQ(Render(r), r.out + ": " + "324x120\n");
}

TEST_F(RenderRequestTest, BadFileNamesNameTheOption) {
  RenderRequest r = Still("still.jpg");
  EXPECT_EQ(Refusal(r), "--out " + r.out + ": expected a .png file name");
  r.video = dir_ + "/v.avi";
  r.duration = 0.1;
  EXPECT_EQ(Refusal(r), "--video " + r.video +
                            ": expected an .mp4 file name (H.264 in MP4)");
  EXPECT_EQ(Files(), 0);
}

}  // namespace
}  // namespace finwing::render
