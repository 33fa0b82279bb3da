// finwing render MODEL: off-screen images of a model with its force
// overlays: one still (--out), a montage over one period (--montage N), a
// strobe image (--strobe N), an MP4 video (--video) and/or PNG frames
// (--frames); --bench times a montage and a video.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plugins/host/simulation.h"
#include "render/request.h"
#include "runner/output/progress.h"
#include "runner/output/version.h"
#include "runner/run/gait_run.h"

namespace finwing::cli {
namespace {

struct RenderOptions {
  render::RenderRequest request;
  std::vector<std::string> gait;
  double initial_speed = run::kNaN;
  bool no_progress = false;
};

// The initial state of `finwing run` (joints on the gait's paths, a fish's
// initial speed) and the gait servo's period, 0 without one.
double StartAsRun(Simulation& sim, double simulated, const RenderOptions& o) {
  run::RunSettings settings;
  settings.duration = simulated;
  settings.average_from = 0;
  if (!std::isnan(o.initial_speed)) settings.initial_speed = o.initial_speed;
  settings.gait = ParsePairs(o.gait, "--gait");
  settings.record = false;
  run::GaitRun run(sim, settings);
  run.Start();
  return run.servo() ? run.servo()->gait().period() : 0;
}

void Run(const RenderOptions& o) {
  render::RenderRequest r = o.request;
  r.start_model = [&o](Simulation& sim, double simulated) {
    return StartAsRun(sim, simulated, o);
  };
  // The model, options and instants are the video's to fingerprint; the
  // program's version stands for how it draws them.
  r.fingerprint = std::string(kVersion) + " " + kGitRevision;
  // The frame count is the video's to decide; the bar starts with it and
  // Finish() draws its last line.
  std::optional<output::ProgressBar> bar;
  r.on_frame = [&bar, &o](long done, long total) {
    if (!bar) bar.emplace("render", total, "frames", !o.no_progress);
    if (done < total) bar->Update(static_cast<double>(done));
  };
  const std::string text = render::Render(r);
  if (bar) bar->Finish();
  std::fputs(text.c_str(), stdout);
}

// What to make and over which simulated times.
void AddWhatOptions(CLI::App& cmd, RenderOptions& o) {
  render::RenderRequest& r = o.request;
  cmd.add_option("model", r.model, "MJCF file")
      ->required()
      ->check(CLI::ExistingFile);
  cmd.add_option("--gait", o.gait,
                 "gait keys key=value over the model's gait servo (as for "
                 "finwing run); its period sets the montage's")
      ->expected(1, -1);
  cmd.add_option("--initial-speed", o.initial_speed,
                 "initial forward speed of a fish [m/s] (0.3, as finwing run)");
  cmd.add_option("--out", r.out, "PNG file (still, montage, strobe)");
  cmd.add_option("--montage", r.montage,
                 "N panels equally spaced over one period, >= 1");
  cmd.add_option("--strobe", r.strobe,
                 "N instants of one period overlaid in one image, >= 1");
  cmd.add_option("--video", r.video,
                 "MP4 file (H.264); an interrupted run leaves FILE.parts/ "
                 "and the same command resumes from it");
  cmd.add_option("--frames", r.frames,
                 "folder for PNG frames (resumable like --video)");
  cmd.add_option("--period", r.period,
                 "period of the motion [s], > 0 (default: the gait's)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--start", r.start,
                 "simulated time before the first instant [s], >= 0")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--duration", r.duration,
                 "simulated time of the video [s], > 0")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--fps", r.fps, "video frames per second, (0, 240]")
      ->check(CLI::Range(1e-3, 240.0));
  cmd.add_option("--slowdown", r.slowdown,
                 "video seconds per simulated second, > 0 (1: real time)")
      ->check(CLI::PositiveNumber);
}

// The look of the images.
void AddLookOptions(CLI::App& cmd, render::RenderRequest& r) {
  cmd.add_option("--size", r.size,
                 "image or panel size WIDTHxHEIGHT [px], at most the "
                 "model's offwidth x offheight")
      ->capture_default_str();
  cmd.add_option("--samples", r.samples,
                 "multisample anti-aliasing samples, >= 0 (default: the "
                 "model's offsamples)")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--columns", r.columns, "montage columns, >= 1")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--camera", r.camera,
                 "top (fitted top view), track[:BODY] (top view following "
                 "BODY, default the root body), free, or a model camera NAME")
      ->capture_default_str();
  cmd.add_option("--distance", r.distance, "camera distance [m], > 0")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--azimuth", r.azimuth, "camera azimuth [deg]");
  cmd.add_option("--elevation", r.elevation,
                 "camera elevation [deg], [-90, 90]")
      ->check(CLI::Range(-90.0, 90.0));
  cmd.add_option("--strobe-frame", r.strobe_frame,
                 "world or body (default: body for a free swimmer)")
      ->check(CLI::IsMember({"world", "body"}));
  render::OverlayOptions& v = r.overlays;
  cmd.add_flag_callback(
      "--no-forces", [&v] { v.forces = false; }, "hide lift and drag arrows");
  cmd.add_flag_callback(
      "--no-flow", [&v] { v.flow = false; }, "hide local flow arrows");
  cmd.add_flag("--downwash", v.downwash, "show downwash arrows");
  cmd.add_flag_callback(
      "--no-trail", [&v] { v.trail = false; }, "hide the nose's path");
  cmd.add_option("--force-scale", v.force_scale,
                 "force arrows [N per m of arrow], > 0 (default: automatic)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--flow-scale", v.flow_scale,
                 "flow arrows [(m/s) per m of arrow], > 0 (default: "
                 "automatic)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--trail-seconds", v.trail_seconds,
                 "length of the nose's path [s], > 0 (default: all)")
      ->check(CLI::PositiveNumber);
  cmd.add_flag("--shadows", r.shadows,
               "draw the lights' shadows (off: they double the render time)");
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "render",
      "Render a model off-screen with force overlays: an image, a montage "
      "over one period, a strobe image, an MP4 video or PNG frames");
  auto o = std::make_shared<RenderOptions>();
  AddWhatOptions(*cmd, *o);
  AddLookOptions(*cmd, o->request);
  cmd->add_option("--segment-frames", o->request.segment_frames,
                  "video frames per resumable segment, >= 1 (default: two "
                  "seconds of video)")
      ->check(CLI::PositiveNumber);
  // For the resume tests: stop as Ctrl-C would after N frames.
  cmd->add_option("--stop-after-frames", o->request.stop_after_frames)
      ->check(CLI::NonNegativeNumber)
      ->group("");
  cmd->add_flag("--quiet", o->no_progress, "No progress bar");
  cmd->add_flag("--bench", o->request.bench,
                "time an 8-panel montage (one period after --start) and a "
                "video following the root body (--duration, default 3 s) at "
                "--size; print the figures");
  cmd->callback([o] { Run(*o); });
}

}  // namespace finwing::cli
