// A video read back with libavformat/libavcodec has the expected frame
// count, size and frame rate; PNG frames land in their folder.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "plugins/host/simulation.h"
#include "render/error.h"
#include "render/jobs.h"
#include "render/png.h"
#include "render/video.h"
#include "tests/temp_dir.h"

namespace finwing::render {
namespace {

std::string ModelPath(const std::string& file) {
  const char* dir = std::getenv("FINWING_MODELS");
  return std::string(dir ? dir : "models") + "/" + file;
}

class RenderedVideo : public test::TempDirTest {};

TEST_F(RenderedVideo, Mp4HasTheFramesSizeAndRateAskedFor) {
  const std::string& dir = dir_;
  auto sim = Simulation::Load(ModelPath("bench_three_foils.xml"));
  VideoJob job;
  job.common.size = {320, 240};
  job.duration = 0.5;
  job.fps = 24;
  job.slowdown = 2;  // 0.5 s simulated -> 1 s of video -> 24 frames
  job.video = dir + "/flag.mp4";
  job.frames = dir + "/frames";
  const VideoStats stats = RenderVideo(*sim, job);
  EXPECT_EQ(stats.frames, 24);
  const VideoInfo info = ReadVideoInfo(job.video);
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.width, 320);
  EXPECT_EQ(info.height, 240);
  EXPECT_NEAR(info.fps, 24.0, 1e-6);
  EXPECT_EQ(info.frames, 24);
  int pngs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(job.frames)) {
    const Image frame = ReadPng(entry.path().string());
    EXPECT_EQ(frame.width, 320);
    EXPECT_EQ(frame.height, 240);
    ++pngs;
  }
  EXPECT_EQ(pngs, 24);
  // Nothing but the outputs: no temporary left beside them.
  EXPECT_EQ(Files(), 25);
}

TEST_F(RenderedVideo, OddSizeIsAClearErrorAndLeavesNoFile) {
  const std::string& dir = dir_;
  auto sim = Simulation::Load(ModelPath("bench_three_foils.xml"));
  VideoJob job;
  job.common.size = {321, 240};
  job.duration = 0.1;
  job.video = dir + "/odd.mp4";
  try {
    RenderVideo(*sim, job);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("even"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace finwing::render
