// finwing render --bench: figures for the targets, an 8-panel
// montage (simulation included) and video frames per second (encoding
// included), at --size.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <sstream>
#include <string>

#include "render/error.h"
#include "render/jobs.h"
#include "render/png.h"
#include "render/request_parts.h"
#include "render/session.h"

namespace finwing::render {
namespace {

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
      .count();
}

// CPU seconds of the process so far, all threads (llvmpipe renders on
// several): on a loaded machine the wall time says more about the load.
double CpuSeconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

// `x` with three significant digits (printf's %.3g).
std::string ThreeDigits(double x) {
  std::ostringstream text;
  text.precision(3);
  text << x;
  return text.str();
}

}  // namespace

std::string RenderBench(const RenderRequest& r) {
  char dir_template[] = "/tmp/finwing-render-bench-XXXXXX";
  if (!mkdtemp(dir_template)) {
    throw RenderError("--bench: cannot make a temporary folder");
  }
  const std::string dir = dir_template;
  MontageJob montage;
  montage.common = CommonJobOf(r);
  montage.count = 8;
  auto t0 = std::chrono::steady_clock::now();
  double c0 = CpuSeconds();
  StartedModel p = LoadAndStart(r, r.start + r.period);
  montage.period = p.period;
  WritePng(RenderMontage(*p.sim, montage), dir + "/montage.png");
  const double montage_s = Seconds(t0);
  const double montage_cpu = CpuSeconds() - c0;

  // The video follows the body, so that it fills the frame as in a real
  // video (a fixed top view over 3 s would shrink it to a few pixels).
  VideoJob video;
  video.common = CommonJobOf(r);
  video.common.camera.kind = CameraSpec::Kind::kTrack;
  video.common.camera.name.clear();
  video.duration = r.duration > 0 ? r.duration : 3.0;
  video.fps = r.fps;
  video.video = dir + "/video.mp4";
  t0 = std::chrono::steady_clock::now();
  c0 = CpuSeconds();
  p = LoadAndStart(r, r.start + video.duration);
  const VideoStats stats = RenderVideo(*p.sim, video);
  const double video_s = Seconds(t0);
  const double video_cpu = CpuSeconds() - c0;
  std::remove((dir + "/montage.png").c_str());
  std::remove((dir + "/video.mp4").c_str());
  std::remove(dir.c_str());
  const double frames = static_cast<double>(stats.frames);
  return "render bench: " + r.model + " at " + r.size + ", " +
         std::to_string(r.samples) + " samples requested (-1: model's)\n" +
         "  montage 8 panels: " + Fixed(montage_s, 3) + " s wall, " +
         Fixed(montage_cpu, 3) + " s CPU (load, simulate " +
         ThreeDigits(r.start + montage.period) +
         " s, render, PNG; target <= 3 s)\n" + "  video " +
         std::to_string(stats.frames) + " frames: " + Fixed(video_s, 3) +
         " s wall, " + Fixed(frames / video_s, 1) + " fps wall, " +
         Fixed(frames / video_cpu, 1) + " fps per CPU second (simulate " +
         Fixed(stats.simulate_seconds, 3) + " s, render and encode " +
         Fixed(stats.render_seconds, 3) + " s; target >= 10 fps)\n";
}

}  // namespace finwing::render
