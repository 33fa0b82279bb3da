#include "render/request.h"

#include <algorithm>
#include <string>

#include "assets/interrupt.h"
#include "assets/output_file.h"
#include "render/error.h"
#include "render/jobs.h"
#include "render/png.h"
#include "render/request_parts.h"
#include "render/session.h"

namespace finwing::render {
namespace {

VideoJob VideoJobOf(const RenderRequest& r, const CommonJob& common) {
  VideoJob job;
  job.common = common;
  job.duration = r.duration;
  job.fps = r.fps;
  job.slowdown = r.slowdown;
  job.video = r.video;
  job.frames = r.frames;
  job.segment_frames = r.segment_frames;
  job.stop_after_frames = r.stop_after_frames;
  job.fingerprint = r.fingerprint;
  job.stop_requested = [] { return assets::InterruptRequested(); };
  job.on_frame = r.on_frame;
  return job;
}

std::string RenderVideoRequest(const RenderRequest& r,
                               const CommonJob& common) {
  if (!(r.duration > 0)) {
    throw RenderError("--video/--frames need --duration S > 0");
  }
  // The muxer writes MP4 whatever the name says.
  if (!r.video.empty() &&
      (r.video.size() < 4 || r.video.substr(r.video.size() - 4) != ".mp4")) {
    throw RenderError("--video " + r.video +
                      ": expected an .mp4 file name (H.264 in MP4)");
  }
  const VideoJob job = VideoJobOf(r, common);
  StartedModel p = LoadAndStart(r, r.start + r.duration);
  // Ctrl-C: stop after the frame in hand, keep what is complete.
  assets::InterruptScope interrupt_scope;
  const VideoStats stats = RenderVideo(*p.sim, job);
  const double total = stats.simulate_seconds + stats.render_seconds;
  const long rendered = stats.frames - stats.resumed_frames;
  std::string text = (r.video.empty() ? r.frames : r.video) + ": " +
                     std::to_string(stats.frames) + " frames";
  if (stats.resumed_frames > 0) {
    text += " (" + std::to_string(stats.resumed_frames) +
            " kept from an interrupted run)";
  }
  return text + ", " + Fixed(rendered / total, 1) + " fps rendered (" +
         Fixed(total, 2) + " s)\n";
}

Image RenderImage(Simulation& sim, const RenderRequest& r,
                  const CommonJob& common, double period) {
  if (r.montage > 0) {
    MontageJob job;
    job.common = common;
    job.count = r.montage;
    job.period = period;
    job.columns = r.columns;
    return RenderMontage(sim, job);
  }
  if (r.strobe > 0) {
    StrobeJob job;
    job.common = common;
    job.count = r.strobe;
    job.period = period;
    if (r.strobe_frame == "body") job.frame = StrobeFrame::kBody;
    if (r.strobe_frame == "world") job.frame = StrobeFrame::kWorld;
    return RenderStrobe(sim, job);
  }
  return RenderStill(sim, common);
}

std::string RenderImageRequest(const RenderRequest& r,
                               const CommonJob& common) {
  const std::string mode = r.montage >= 0  ? "--montage"
                           : r.strobe >= 0 ? "--strobe"
                                           : "finwing render";
  if (r.out.empty()) throw RenderError(mode + " needs --out FILE.png");
  if (r.out.size() < 4 || r.out.substr(r.out.size() - 4) != ".png") {
    throw RenderError("--out " + r.out + ": expected a .png file name");
  }
  if (r.montage == 0 || r.strobe == 0) {
    throw RenderError(mode + " 0: the number of instants must be >= 1");
  }
  // The output file exists (as a temporary) before the simulation, so that
  // an unwritable path fails at once.
  assets::OutputFile out(r.out, "--out");
  StartedModel p = LoadAndStart(r, r.start + std::max(r.period, 1e-9));
  const Image image = RenderImage(*p.sim, r, common, p.period);
  WritePng(image, out);
  return r.out + ": " + std::to_string(image.width) + "x" +
         std::to_string(image.height) + "\n";
}

}  // namespace

CommonJob CommonJobOf(const RenderRequest& r) {
  CommonJob job;
  job.size = ParseSize(r.size, "--size");
  job.samples = r.samples;
  job.shadows = r.shadows;
  job.camera = ParseCameraSpec(r.camera);
  if (r.distance > 0) job.camera.distance = r.distance;
  if (std::isfinite(r.azimuth)) job.camera.azimuth_deg = r.azimuth;
  if (std::isfinite(r.elevation)) job.camera.elevation_deg = r.elevation;
  job.overlays = r.overlays;
  job.start = r.start;
  return job;
}

StartedModel LoadAndStart(const RenderRequest& r, double simulated) {
  StartedModel p;
  p.sim = Simulation::Load(r.model);
  // Checked here, where the model's file is known, before the simulation.
  const RenderSize size = ParseSize(r.size, "--size");
  const mjVisual& vis = p.sim->model()->vis;
  if (size.width > vis.global.offwidth || size.height > vis.global.offheight) {
    throw RenderError(
        r.model + ": --size " + r.size + " does not fit the model's " +
        "off-screen buffer of " + std::to_string(vis.global.offwidth) + "x" +
        std::to_string(vis.global.offheight) +
        " (width <= offwidth, height <= offheight); raise <visual><global " +
        "offwidth=\"...\" offheight=\"...\"/> in the model or ask for a " +
        "smaller --size");
  }
  const double motion_period = r.start_model(*p.sim, std::max(simulated, 1e-9));
  p.period = r.period > 0 ? r.period : motion_period;
  return p;
}

std::string Render(const RenderRequest& request) {
  if (request.bench) return RenderBench(request);
  const int modes = (request.montage >= 0) + (request.strobe >= 0) +
                    (!request.video.empty() || !request.frames.empty());
  if (modes > 1) {
    throw RenderError("choose one of --montage, --strobe and --video/--frames");
  }
  const CommonJob common = CommonJobOf(request);
  if (!request.video.empty() || !request.frames.empty()) {
    return RenderVideoRequest(request, common);
  }
  return RenderImageRequest(request, common);
}

}  // namespace finwing::render
