// finwing render MODEL: off-screen images of a model with its force
// overlays: one still (--out), a montage over one period (--montage N), a
// strobe image (--strobe N), an MP4 video (--video) and/or PNG frames
// (--frames); --bench times a montage and a video.
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "assets/output_file.h"
#include "plugins/host/simulation.h"
#include "render/error.h"
#include "render/jobs.h"
#include "render/png.h"
#include "runner/cli/commands.h"
#include "runner/output/progress.h"
#include "runner/output/version.h"
#include "runner/run/gait_run.h"

namespace finwing::cli {
namespace {

struct RenderOptions {
  std::string model;
  std::vector<std::string> gait;
  double initial_speed = run::kNaN;
  std::string out;
  int montage = -1;
  int strobe = -1;
  std::string video;
  std::string frames;
  double period = 0;
  double start = 0;
  double duration = 0;
  double fps = 30;
  double slowdown = 1;
  std::string size = "640x480";
  int samples = -1;
  int columns = 0;
  std::string camera = "top";
  double distance = 0, azimuth = NAN, elevation = NAN;
  std::string strobe_frame;
  bool no_forces = false, no_flow = false, downwash = false, no_trail = false;
  double force_scale = 0, flow_scale = 0, trail_seconds = 0;
  bool no_progress = false;
  bool shadows = false;
  bool bench = false;
  int segment_frames = 0;
  long stop_after_frames = -1;
};

std::atomic<bool> g_interrupted{false};

extern "C" void OnRenderInterrupt(int) { g_interrupted.store(true); }

// Ctrl-C during a video: stop after the frame in hand, keep what is complete.
class InterruptScope {
 public:
  InterruptScope() {
    g_interrupted.store(false);
    old_int_ = std::signal(SIGINT, OnRenderInterrupt);
    old_term_ = std::signal(SIGTERM, OnRenderInterrupt);
  }
  ~InterruptScope() {
    std::signal(SIGINT, old_int_);
    std::signal(SIGTERM, old_term_);
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  void (*old_int_)(int);
  void (*old_term_)(int);
};

render::CommonJob Common(const RenderOptions& o) {
  render::CommonJob job;
  job.size = render::ParseSize(o.size, "--size");
  job.samples = o.samples;
  job.shadows = o.shadows;
  job.camera = render::ParseCameraSpec(o.camera);
  if (o.distance > 0) job.camera.distance = o.distance;
  if (std::isfinite(o.azimuth)) job.camera.azimuth_deg = o.azimuth;
  if (std::isfinite(o.elevation)) job.camera.elevation_deg = o.elevation;
  job.overlays.forces = !o.no_forces;
  job.overlays.flow = !o.no_flow;
  job.overlays.downwash = o.downwash;
  job.overlays.trail = !o.no_trail;
  job.overlays.force_scale = o.force_scale;
  job.overlays.flow_scale = o.flow_scale;
  job.overlays.trail_seconds = o.trail_seconds;
  job.start = o.start;
  return job;
}

// A loaded model at the initial state of `finwing run` (joints on the gait's
// paths, a fish's initial speed) and the period of its gait: --period, else
// the gait servo's, else 0.
struct Prepared {
  std::unique_ptr<Simulation> sim;
  double period = 0;
};

Prepared Prepare(const RenderOptions& o, double simulated) {
  Prepared p;
  p.sim = Simulation::Load(o.model);
  // Checked here, where the model's file is known, before the simulation.
  const render::RenderSize size = render::ParseSize(o.size, "--size");
  const mjVisual& vis = p.sim->model()->vis;
  if (size.width > vis.global.offwidth || size.height > vis.global.offheight) {
    throw render::RenderError(
        o.model + ": --size " + o.size + " does not fit the model's " +
        "off-screen buffer of " + std::to_string(vis.global.offwidth) + "x" +
        std::to_string(vis.global.offheight) +
        " (width <= offwidth, height <= offheight); raise <visual><global " +
        "offwidth=\"...\" offheight=\"...\"/> in the model or ask for a " +
        "smaller --size");
  }
  run::RunSettings settings;
  settings.duration = std::max(simulated, 1e-9);
  settings.average_from = 0;
  settings.initial_speed = o.initial_speed;
  settings.gait = ParsePairs(o.gait, "--gait");
  settings.record = false;
  run::GaitRun run(*p.sim, settings);
  run.Start();
  p.period = o.period > 0  ? o.period
             : run.servo() ? run.servo()->gait().period()
                           : 0;
  return p;
}

void RequirePng(const std::string& out, const std::string& mode) {
  if (out.empty()) throw render::RenderError(mode + " needs --out FILE.png");
  if (out.size() < 4 || out.substr(out.size() - 4) != ".png") {
    throw render::RenderError("--out " + out + ": expected a .png file name");
  }
}

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
      .count();
}

// CPU seconds of the process so far, all threads (llvmpipe renders on
// several): on a loaded machine the wall time says more about the load.
double CpuSeconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

// Figures for the targets: an 8-panel montage (simulation included)
// and video frames per second (encoding included), at --size.
void Bench(const RenderOptions& o) {
  char dir_template[] = "/tmp/finwing-render-bench-XXXXXX";
  if (!mkdtemp(dir_template)) {
    throw render::RenderError("--bench: cannot make a temporary folder");
  }
  const std::string dir = dir_template;
  render::MontageJob montage;
  montage.common = Common(o);
  montage.count = 8;
  auto t0 = std::chrono::steady_clock::now();
  double c0 = CpuSeconds();
  Prepared p = Prepare(o, o.start + o.period);
  montage.period = p.period;
  const render::Image image = render::RenderMontage(*p.sim, montage);
  render::WritePng(image, dir + "/montage.png");
  const double montage_s = Seconds(t0);
  const double montage_cpu = CpuSeconds() - c0;

  // The video follows the body, so that it fills the frame as in a real
  // video (a fixed top view over 3 s would shrink it to a few pixels).
  render::VideoJob video;
  video.common = Common(o);
  video.common.camera.kind = render::CameraSpec::Kind::kTrack;
  video.common.camera.name.clear();
  video.duration = o.duration > 0 ? o.duration : 3.0;
  video.fps = o.fps;
  video.video = dir + "/video.mp4";
  t0 = std::chrono::steady_clock::now();
  c0 = CpuSeconds();
  p = Prepare(o, o.start + video.duration);
  const render::VideoStats stats = render::RenderVideo(*p.sim, video);
  const double video_s = Seconds(t0);
  const double video_cpu = CpuSeconds() - c0;
  std::remove((dir + "/montage.png").c_str());
  std::remove((dir + "/video.mp4").c_str());
  std::remove(dir.c_str());
  std::printf("render bench: %s at %s, %d samples requested (-1: model's)\n",
              o.model.c_str(), o.size.c_str(), o.samples);
  std::printf(
      "  montage 8 panels: %.3f s wall, %.3f s CPU (load, "
      "simulate %.3g s, render, PNG; target <= 3 s)\n",
      montage_s, montage_cpu, o.start + montage.period);
  std::printf(
      "  video %ld frames: %.3f s wall, %.1f fps wall, %.1f fps per "
      "CPU second (simulate %.3f s, render and encode %.3f s; target "
      ">= 10 fps)\n",
      stats.frames, video_s, stats.frames / video_s, stats.frames / video_cpu,
      stats.simulate_seconds, stats.render_seconds);
}

void Run(const RenderOptions& o) {
  if (o.bench) return Bench(o);
  const int modes = (o.montage >= 0) + (o.strobe >= 0) +
                    (!o.video.empty() || !o.frames.empty());
  if (modes > 1) {
    throw render::RenderError(
        "choose one of --montage, --strobe and --video/--frames");
  }
  const render::CommonJob common = Common(o);
  if (!o.video.empty() || !o.frames.empty()) {
    if (!(o.duration > 0)) {
      throw render::RenderError("--video/--frames need --duration S > 0");
    }
    // The muxer writes MP4 whatever the name says.
    if (!o.video.empty() &&
        (o.video.size() < 4 || o.video.substr(o.video.size() - 4) != ".mp4")) {
      throw render::RenderError("--video " + o.video +
                                ": expected an .mp4 file name (H.264 in MP4)");
    }
    render::VideoJob job;
    job.common = common;
    job.duration = o.duration;
    job.fps = o.fps;
    job.slowdown = o.slowdown;
    job.video = o.video;
    job.frames = o.frames;
    job.segment_frames = o.segment_frames;
    job.stop_after_frames = o.stop_after_frames;
    // The model, options and instants are RenderVideo's to fingerprint;
    // the program's version stands for how it draws them.
    job.fingerprint = std::string(kVersion) + " " + kGitRevision;
    job.stop_requested = [] { return g_interrupted.load(); };
    // The frame count is RenderVideo's to decide; the bar starts with it
    // and Finish() draws its last line.
    std::optional<output::ProgressBar> bar;
    job.on_frame = [&bar, &o](long done, long total) {
      if (!bar) bar.emplace("render", total, "frames", !o.no_progress);
      if (done < total) bar->Update(static_cast<double>(done));
    };
    Prepared p = Prepare(o, o.start + o.duration);
    InterruptScope interrupt_scope;
    const render::VideoStats stats = render::RenderVideo(*p.sim, job);
    if (bar) bar->Finish();
    const double total = stats.simulate_seconds + stats.render_seconds;
    const long rendered = stats.frames - stats.resumed_frames;
    std::printf("%s: %ld frames",
                (o.video.empty() ? o.frames : o.video).c_str(), stats.frames);
    if (stats.resumed_frames > 0) {
      std::printf(" (%ld kept from an interrupted run)", stats.resumed_frames);
    }
    std::printf(", %.1f fps rendered (%.2f s)\n", rendered / total, total);
    return;
  }
  const std::string mode = o.montage >= 0  ? "--montage"
                           : o.strobe >= 0 ? "--strobe"
                                           : "finwing render";
  RequirePng(o.out, mode);
  if (o.montage == 0 || o.strobe == 0) {
    throw render::RenderError(mode + " 0: the number of instants must be >= 1");
  }
  // The output file exists (as a temporary) before the simulation, so that
  // an unwritable path fails at once.
  assets::OutputFile out(o.out, "--out");
  Prepared p = Prepare(o, o.start + std::max(o.period, 1e-9));
  Simulation& sim = *p.sim;
  render::Image image;
  if (o.montage > 0) {
    render::MontageJob job;
    job.common = common;
    job.count = o.montage;
    job.period = p.period;
    job.columns = o.columns;
    image = render::RenderMontage(sim, job);
  } else if (o.strobe > 0) {
    render::StrobeJob job;
    job.common = common;
    job.count = o.strobe;
    job.period = p.period;
    if (o.strobe_frame == "body") job.frame = render::StrobeFrame::kBody;
    if (o.strobe_frame == "world") job.frame = render::StrobeFrame::kWorld;
    image = render::RenderStrobe(sim, job);
  } else {
    image = render::RenderStill(sim, common);
  }
  render::WritePng(image, out);
  std::printf("%s: %dx%d\n", o.out.c_str(), image.width, image.height);
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "render",
      "Render a model off-screen with force overlays: an image, a montage "
      "over one period, a strobe image, an MP4 video or PNG frames");
  auto o = std::make_shared<RenderOptions>();
  cmd->add_option("model", o->model, "MJCF file")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--gait", o->gait,
                  "gait keys key=value over the model's gait servo (as for "
                  "finwing run); its period sets the montage's")
      ->expected(1, -1);
  cmd->add_option(
      "--initial-speed", o->initial_speed,
      "initial forward speed of a fish [m/s] (0.3, as finwing run)");
  cmd->add_option("--out", o->out, "PNG file (still, montage, strobe)");
  cmd->add_option("--montage", o->montage,
                  "N panels equally spaced over one period, >= 1");
  cmd->add_option("--strobe", o->strobe,
                  "N instants of one period overlaid in one image, >= 1");
  cmd->add_option("--video", o->video,
                  "MP4 file (H.264); an interrupted run leaves FILE.parts/ "
                  "and the same command resumes from it");
  cmd->add_option("--frames", o->frames,
                  "folder for PNG frames (resumable like --video)");
  cmd->add_option("--period", o->period,
                  "period of the motion [s], > 0 (default: the gait's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--start", o->start,
                  "simulated time before the first instant [s], >= 0")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--duration", o->duration,
                  "simulated time of the video [s], > 0")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--fps", o->fps, "video frames per second, (0, 240]")
      ->check(CLI::Range(1e-3, 240.0));
  cmd->add_option("--slowdown", o->slowdown,
                  "video seconds per simulated second, > 0 (1: real time)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--size", o->size,
                  "image or panel size WIDTHxHEIGHT [px], at most the "
                  "model's offwidth x offheight")
      ->capture_default_str();
  cmd->add_option("--samples", o->samples,
                  "multisample anti-aliasing samples, >= 0 (default: the "
                  "model's offsamples)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--columns", o->columns, "montage columns, >= 1")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--camera", o->camera,
                  "top (fitted top view), track[:BODY] (top view following "
                  "BODY, default the root body), free, or a model camera NAME")
      ->capture_default_str();
  cmd->add_option("--distance", o->distance, "camera distance [m], > 0")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--azimuth", o->azimuth, "camera azimuth [deg]");
  cmd->add_option("--elevation", o->elevation,
                  "camera elevation [deg], [-90, 90]")
      ->check(CLI::Range(-90.0, 90.0));
  cmd->add_option("--strobe-frame", o->strobe_frame,
                  "world or body (default: body for a free swimmer)")
      ->check(CLI::IsMember({"world", "body"}));
  cmd->add_flag("--no-forces", o->no_forces, "hide lift and drag arrows");
  cmd->add_flag("--no-flow", o->no_flow, "hide local flow arrows");
  cmd->add_flag("--downwash", o->downwash, "show downwash arrows");
  cmd->add_flag("--no-trail", o->no_trail, "hide the nose's path");
  cmd->add_option("--force-scale", o->force_scale,
                  "force arrows [N per m of arrow], > 0 (default: automatic)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--flow-scale", o->flow_scale,
                  "flow arrows [(m/s) per m of arrow], > 0 (default: "
                  "automatic)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--trail-seconds", o->trail_seconds,
                  "length of the nose's path [s], > 0 (default: all)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--shadows", o->shadows,
                "draw the lights' shadows (off: they double the render time)");
  cmd->add_option("--segment-frames", o->segment_frames,
                  "video frames per resumable segment, >= 1 (default: two "
                  "seconds of video)")
      ->check(CLI::PositiveNumber);
  // For the resume tests: stop as Ctrl-C would after N frames.
  cmd->add_option("--stop-after-frames", o->stop_after_frames)
      ->check(CLI::NonNegativeNumber)
      ->group("");
  cmd->add_flag("--no-progress", o->no_progress, "no progress bar");
  cmd->add_flag("--bench", o->bench,
                "time an 8-panel montage (one period after --start) and a "
                "video following the root body (--duration, default 3 s) at "
                "--size; print the figures");
  cmd->callback([o] { Run(*o); });
}

}  // namespace finwing::cli
