// RenderVideo's promises: the same job gives the same bytes; a run stopped
// part-way (even inside a segment, with a kill's leftovers in the work
// folder) resumes to the bytes of an uninterrupted run; another job does not
// reuse the stale parts; the joined MP4 decodes to every frame on time.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "plugins/host/simulation.h"
#include "render/error.h"
#include "render/jobs.h"
#include "render/video.h"
#include "tests/temp_dir.h"

namespace finwing::render {
namespace {

namespace fs = std::filesystem;

std::string ModelPath(const std::string& file) {
  const char* dir = std::getenv("FINWING_MODELS");
  return std::string(dir ? dir : "models") + "/" + file;
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int Entries(const std::string& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += !e.is_directory();
  return n;
}

class RenderResume : public test::TempDirTest {
 protected:
  // 0.5 s simulated, slowed down twice, at 24 fps: 24 frames, in segments of
  // 5 (the last one of 4).
  VideoJob Job(const std::string& name) const {
    VideoJob job;
    job.common.size = {160, 120};
    job.duration = 0.5;
    job.fps = 24;
    job.slowdown = 2;
    job.segment_frames = 5;
    job.video = dir_ + "/" + name;
    return job;
  }
  // A fresh simulation for every run, as a new process would have.
  static VideoStats Render(const VideoJob& job) {
    auto sim = Simulation::Load(ModelPath("bench_three_foils.xml"));
    return RenderVideo(*sim, job);
  }
  // Runs `job` until RenderInterrupted, which it must throw.
  static void Interrupt(const VideoJob& job) {
    try {
      Render(job);
      FAIL() << "not interrupted";
    } catch (const RenderInterrupted& e) {
      EXPECT_NE(std::string(e.what()).find("resumes"), std::string::npos)
          << e.what();
    }
  }
};

TEST_F(RenderResume, SameJobSameBytesAndEveryFrameOnTime) {
  const VideoStats a = Render(Job("a.mp4"));
  Render(Job("b.mp4"));
  EXPECT_EQ(a.frames, 24);
  EXPECT_EQ(a.resumed_frames, 0);
  const std::string bytes = Slurp(dir_ + "/a.mp4");
  ASSERT_FALSE(bytes.empty());
  EXPECT_TRUE(bytes == Slurp(dir_ + "/b.mp4"));
  const VideoInfo info = ReadVideoInfo(dir_ + "/a.mp4");
  EXPECT_EQ(info.frames, 24);
  EXPECT_NEAR(info.fps, 24, 1e-6);
  EXPECT_NEAR(info.duration, 1.0, 0.5 / 24);
  // Segments joined end to end: no gap, no overlap.
  EXPECT_NEAR(info.first_time, 0, 1e-9);
  EXPECT_NEAR(info.last_time, 23.0 / 24, 1e-6);
  // The work folder went with the join.
  EXPECT_EQ(Files(), 2);
}

TEST_F(RenderResume, StoppedInsideASegmentResumesToTheSameBytes) {
  Render(Job("whole.mp4"));
  VideoJob job = Job("resumed.mp4");
  const std::string parts = job.video + ".parts";
  job.stop_after_frames = 12;  // two segments and two frames of the third
  Interrupt(job);
  EXPECT_FALSE(fs::exists(job.video));
  EXPECT_TRUE(fs::exists(parts + "/segment_000001.mp4"));
  EXPECT_FALSE(fs::exists(parts + "/segment_000002.mp4"));
  EXPECT_EQ(Entries(parts), 3);  // the manifest and two segments
  // What a kill in the middle of a write leaves: a temporary, never trusted.
  std::ofstream(parts + "/segment_000002.mp4.tmp-Xy12Ab") << "cut short";
  job.stop_after_frames = -1;
  const VideoStats stats = Render(job);
  EXPECT_EQ(stats.resumed_frames, 10);
  EXPECT_TRUE(Slurp(job.video) == Slurp(dir_ + "/whole.mp4"));
  EXPECT_FALSE(fs::exists(parts));
  EXPECT_EQ(ReadVideoInfo(job.video).frames, 24);
}

TEST_F(RenderResume, AnotherFrameRateStartsAfresh) {
  VideoJob job = Job("v.mp4");
  job.stop_after_frames = 10;
  Interrupt(job);
  EXPECT_EQ(Entries(job.video + ".parts"), 3);
  job.stop_after_frames = -1;
  job.fps = 20;  // 20 frames, four segments
  const VideoStats stats = Render(job);
  EXPECT_EQ(stats.resumed_frames, 0);
  EXPECT_EQ(stats.frames, 20);
  VideoJob fresh = Job("fresh.mp4");
  fresh.fps = 20;
  Render(fresh);
  EXPECT_TRUE(Slurp(job.video) == Slurp(fresh.video));
  const VideoInfo info = ReadVideoInfo(job.video);
  EXPECT_EQ(info.frames, 20);
  EXPECT_NEAR(info.last_time, 19.0 / 20, 1e-6);
}

TEST_F(RenderResume, PngFramesResumeToTheSameBytes) {
  VideoJob whole = Job("");
  whole.video.clear();
  whole.frames = dir_ + "/whole";
  Render(whole);
  VideoJob job = whole;
  job.frames = dir_ + "/resumed";
  job.stop_after_frames = 7;
  Interrupt(job);
  EXPECT_EQ(Entries(job.frames), 8);  // seven frames and the journal
  job.stop_after_frames = -1;
  EXPECT_EQ(Render(job).resumed_frames, 7);
  int frames = 0;
  for (const auto& e : fs::directory_iterator(whole.frames)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(Slurp(e.path().string()) == Slurp(job.frames + "/" + name))
        << name;
    ++frames;
  }
  EXPECT_EQ(frames, 24);
  EXPECT_EQ(Entries(job.frames), 24);  // the journal is gone
}

TEST_F(RenderResume, FilesFinwingDidNotWriteAreLeftAlone) {
  VideoJob job = Job("v.mp4");
  fs::create_directory(job.video + ".parts");
  std::ofstream(job.video + ".parts/notes.txt") << "mine";
  try {
    Render(job);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("notes.txt"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::exists(job.video + ".parts/notes.txt"));
  EXPECT_FALSE(fs::exists(job.video));
}

}  // namespace
}  // namespace finwing::render
