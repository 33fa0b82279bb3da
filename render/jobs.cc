#include "render/jobs.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "render/error.h"
#include "render/png.h"
#include "render/recorder.h"
#include "render/video.h"

namespace finwing::render {
namespace {

// Scene geoms beyond the model's: arrows (up to four per foil), the trail
// and the strobe's copies and numbers.
int SceneGeoms(const mjModel* m, int copies) {
  return (m->ngeom + m->nsite + 8) * (copies + 1) + 1000;
}

// The common part of every job: the recorded instants, their scales and
// camera fit, and a renderer for them.
struct Session {
  Session(Simulation& sim, const CommonJob& job, int copies)
      : sim(sim),
        job(job),
        recorder(sim, job.overlays),
        camera(sim.model(), job.camera),
        scratch(mj_makeData(sim.model())) {
    // The renderer first: a size beyond the off-screen buffer fails before
    // any simulation.
    renderer = std::make_unique<Renderer>(sim.model(), job.size, job.samples,
                                          SceneGeoms(sim.model(), copies),
                                          job.shadows);
  }
  ~Session() { mj_deleteData(scratch); }

  void Prepare(const std::vector<Instant>& instants) {
    const mjModel* m = sim.model();
    style = DefaultStyle(m, job.overlays);
    std::vector<const std::vector<VectorSample>*> all;
    double speed = 0;
    for (const Instant& in : instants) {
      all.push_back(&in.vectors);
      speed = std::max(speed, in.relative_speed);
    }
    style.scales =
        ChooseScales(all, speed, ArrowLength(m, sim.plugins()), job.overlays);
    Bounds bounds = InstantsBounds(m, recorder, instants, scratch);
    // The arrows belong in the picture too.
    for (const Instant& in : instants) {
      for (const VectorSample& v : in.vectors) {
        const bool force =
            v.kind == Quantity::kLift || v.kind == Quantity::kDrag;
        const Eigen::Vector3d arrow =
            v.value / (force ? style.scales.force : style.scales.flow);
        bounds.Add(v.origin);
        bounds.Add(v.kind == Quantity::kFlow
                       ? Eigen::Vector3d(v.origin - arrow)
                       : Eigen::Vector3d(v.origin + arrow));
      }
    }
    camera.Fit(bounds, static_cast<double>(job.size.width) / job.size.height);
    style.overlay_offset =
        OverlayOffset(camera, bounds, instants, style.arrow_width);
  }

  // The legend of what the instants show: the quantities the foils gave
  // and the trail when the nose moved.
  // `vectors` false: the image draws no arrows (a strobe image).
  std::vector<Caption> LegendCaption(const std::vector<Instant>& instants,
                                     bool vectors = true) {
    std::vector<VectorSample> shown;
    for (const Instant& in : instants) {
      if (!vectors) break;
      shown.insert(shown.end(), in.vectors.begin(), in.vectors.end());
    }
    const std::vector<Eigen::Vector3d> path =
        instants.empty() ? std::vector<Eigen::Vector3d>{}
                         : recorder.TrailAt(instants.back(), 0, 2);
    const bool moved = path.size() == 2 && (path[1] - path[0]).norm() > 0;
    const std::string legend = Legend(job.overlays, style.scales, shown, moved);
    if (legend.empty()) return {};
    return {Caption{mjGRID_BOTTOMLEFT, legend, "", false}};
  }

  Simulation& sim;
  const CommonJob& job;
  Recorder recorder;
  Camera camera;
  mjData* scratch;
  std::unique_ptr<Renderer> renderer;
  Style style;
};

void CheckPeriod(double period, int count, const std::string& what) {
  if (count < 1) {
    throw RenderError(what + " " + std::to_string(count) +
                      ": the number of instants must be >= 1");
  }
  if (!(period > 0) || !std::isfinite(period)) {
    throw RenderError(what + ": the period must be > 0 s; the model has no " +
                      "gait servo, give --period S");
  }
}

std::string Fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, x);
  return buf;
}

void MakeFolder(const std::string& dir) {
  struct stat st;
  if (stat(dir.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) {
      throw RenderError("--frames " + dir + ": exists and is not a folder");
    }
    return;
  }
  if (mkdir(dir.c_str(), 0777) != 0) {
    throw RenderError("--frames " + dir + ": cannot create the folder (" +
                      std::strerror(errno) + ")");
  }
}

}  // namespace

std::vector<double> PeriodTimes(double start, double period, int count) {
  std::vector<double> times;
  for (int k = 0; k < count; ++k) times.push_back(start + k * period / count);
  return times;
}

Image RenderStill(Simulation& sim, const CommonJob& job) {
  Session s(sim, job, 0);
  const std::vector<Instant> instants = s.recorder.Record({job.start});
  s.Prepare(instants);
  std::vector<Caption> captions = s.LegendCaption(instants);
  captions.push_back({mjGRID_TOPLEFT, "t", Fixed(instants[0].time, 3) + " s"});
  return DrawInstant(*s.renderer, s.camera, s.recorder, instants[0], s.scratch,
                     s.style, captions);
}

Image RenderMontage(Simulation& sim, const MontageJob& job) {
  CheckPeriod(job.period, job.count, "--montage");
  const GridLayout layout =
      MontageLayout(job.count, job.common.size.width, job.common.size.height,
                    job.gap, job.columns);
  Session s(sim, job.common, 0);
  const std::vector<Instant> instants =
      s.recorder.Record(PeriodTimes(job.common.start, job.period, job.count));
  s.Prepare(instants);
  std::vector<Image> panels;
  const std::vector<Caption> legend = s.LegendCaption(instants);
  for (int k = 0; k < job.count; ++k) {
    std::vector<Caption> captions = legend;
    captions.push_back(
        {mjGRID_TOPLEFT,
         "phase " + std::to_string(k) + "/" + std::to_string(job.count),
         Fixed(360.0 * k / job.count, 1) +
             " deg   t = " + Fixed(instants[k].time, 3) + " s"});
    panels.push_back(DrawInstant(*s.renderer, s.camera, s.recorder, instants[k],
                                 s.scratch, s.style, captions));
  }
  return ComposeGrid(panels, layout);
}

Image RenderStrobe(Simulation& sim, const StrobeJob& job) {
  CheckPeriod(job.period, job.count, "--strobe");
  Session s(sim, job.common, job.count);
  const std::vector<Instant> instants =
      s.recorder.Record(PeriodTimes(job.common.start, job.period, job.count));
  s.Prepare(instants);
  const StrobeFrame frame = job.frame.value_or(DefaultStrobeFrame(sim.model()));
  std::vector<Caption> captions;
  if (frame == StrobeFrame::kWorld) captions = s.LegendCaption(instants, false);
  captions.push_back(
      {mjGRID_TOPLEFT,
       std::to_string(job.count) + " instants over " + Fixed(job.period, 3) +
           " s",
       frame == StrobeFrame::kBody ? "body frame" : "world frame"});
  return DrawStrobe(*s.renderer, s.camera, s.recorder, instants, s.scratch,
                    s.style, frame, captions);
}

VideoStats RenderVideo(Simulation& sim, const VideoJob& job) {
  if (!(job.duration > 0) || !std::isfinite(job.duration)) {
    throw RenderError("--duration: expected a simulated time > 0 s");
  }
  if (!(job.slowdown > 0) || !std::isfinite(job.slowdown)) {
    throw RenderError("--slowdown: expected a factor > 0");
  }
  if (job.video.empty() && job.frames.empty()) {
    throw RenderError("give --video FILE.mp4 or --frames DIR");
  }
  const long n = std::lround(job.duration * job.fps * job.slowdown);
  if (n < 1) {
    throw RenderError("--duration x --fps x --slowdown gives no frame");
  }
  // Outputs open first: a bad path fails before the simulation runs.
  std::unique_ptr<VideoWriter> writer;
  if (!job.video.empty()) {
    writer = std::make_unique<VideoWriter>(
        job.video, VideoSettings{job.common.size.width, job.common.size.height,
                                 job.fps, job.crf});
  }
  if (!job.frames.empty()) MakeFolder(job.frames);
  Session s(sim, job.common, 0);
  VideoStats stats;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> times;
  for (long k = 0; k < n; ++k) {
    times.push_back(job.common.start + k / (job.fps * job.slowdown));
  }
  const std::vector<Instant> instants = s.recorder.Record(times);
  s.Prepare(instants);
  const auto t1 = std::chrono::steady_clock::now();
  stats.simulate_seconds = std::chrono::duration<double>(t1 - t0).count();
  const std::vector<Caption> legend = s.LegendCaption(instants);
  for (long k = 0; k < n; ++k) {
    std::vector<Caption> captions = legend;
    captions.push_back(
        {mjGRID_TOPLEFT, "t", Fixed(instants[k].time, 3) + " s", false});
    const Image frame = DrawInstant(*s.renderer, s.camera, s.recorder,
                                    instants[k], s.scratch, s.style, captions);
    if (writer) writer->Add(frame);
    if (!job.frames.empty()) {
      char name[32];
      std::snprintf(name, sizeof(name), "/frame_%06ld.png", k);
      WritePng(frame, job.frames + name, "--frames");
    }
    if (job.on_frame) job.on_frame(k + 1, n);
  }
  if (writer) writer->Close();
  stats.frames = n;
  stats.render_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1)
          .count();
  return stats;
}

}  // namespace finwing::render
