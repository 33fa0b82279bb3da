// RenderVideo: the whole simulation first (one camera fit and one arrow
// scale for every frame), then the frames, into MP4 segments and/or PNG
// files, skipping those an interrupted run of the same command completed.
// Re-simulating on resume rather than restoring a saved state costs little
// (the simulation is a few percent of the render) and gives bit-identical
// instants by the same determinism that makes two runs agree; the instants
// are part of the fingerprint, so a build that simulates differently
// starts afresh instead of mixing frames.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/error.h"
#include "render/jobs.h"
#include "render/parts.h"
#include "render/png.h"
#include "render/session.h"
#include "render/video.h"

namespace finwing::render {
namespace {

// The compiled model as MuJoCo saves it, meshes and textures included.
void AddModel(const mjModel* m, Digest& d) {
  const int size = mj_sizeModel(m);
  std::vector<unsigned char> buffer(size);
  mj_saveModel(m, nullptr, buffer.data(), size);
  d.Bytes(buffer.data(), buffer.size());
}

void AddVector(const Eigen::Vector3d& v, Digest& d) { d.Reals(v.data(), 3); }

// Everything a frame depends on: the options, the model, the recorded
// instants and path, and the scales and camera fit chosen from them.
Digest FramesDigest(const VideoJob& job, const Session& s,
                    const std::vector<Instant>& instants) {
  Digest d;
  d.Text("finwing render frames 1").Text(job.fingerprint);
  const CommonJob& c = job.common;
  d.Int(c.size.width).Int(c.size.height).Int(c.samples).Int(c.shadows);
  d.Int(static_cast<int>(c.camera.kind)).Text(c.camera.name);
  for (const std::optional<double>& x :
       {c.camera.distance, c.camera.azimuth_deg, c.camera.elevation_deg}) {
    d.Int(x.has_value()).Real(x.value_or(0));
  }
  const OverlayOptions& o = c.overlays;
  d.Int(o.forces).Int(o.flow).Int(o.downwash).Int(o.trail);
  d.Real(o.force_scale).Real(o.flow_scale).Real(o.trail_seconds);
  d.Real(c.start).Real(job.duration).Real(job.fps).Real(job.slowdown);
  AddModel(s.sim.model(), d);
  d.Int(static_cast<int64_t>(instants.size()));
  for (const Instant& in : instants) {
    d.Real(in.time).Reals(in.qpos.data(), in.qpos.size());
    d.Reals(in.mocap_pos.data(), in.mocap_pos.size());
    d.Reals(in.mocap_quat.data(), in.mocap_quat.size());
    d.Int(static_cast<int64_t>(in.vectors.size()));
    for (const VectorSample& v : in.vectors) {
      d.Int(static_cast<int>(v.kind));
      AddVector(v.origin, d);
      AddVector(v.value, d);
    }
    d.Real(in.relative_speed).Int(static_cast<int64_t>(in.trail_end));
    AddVector(in.tip, d);
    AddVector(in.beyond_tip, d);
  }
  for (const TrailPoint& p : s.recorder.trail()) {
    d.Real(p.time);
    AddVector(p.p_W, d);
  }
  const Style& style = s.style;
  d.Real(style.scales.force).Real(style.scales.flow);
  d.Real(style.arrow_width).Real(style.trail_width);
  AddVector(style.overlay_offset, d);
  const mjvCamera& cam = s.camera.base();
  d.Int(cam.type).Int(cam.fixedcamid).Int(cam.trackbodyid);
  d.Reals(cam.lookat, 3).Real(cam.distance).Real(cam.azimuth);
  d.Real(cam.elevation);
  return d;
}

void CheckJob(const VideoJob& job) {
  if (!(job.duration > 0) || !std::isfinite(job.duration)) {
    throw RenderError("--duration: expected a simulated time > 0 s");
  }
  if (!(job.slowdown > 0) || !std::isfinite(job.slowdown)) {
    throw RenderError("--slowdown: expected a factor > 0");
  }
  if (job.segment_frames < 0) {
    throw RenderError("--segment-frames: expected a frame count >= 1");
  }
  if (job.video.empty() && job.frames.empty()) {
    throw RenderError("give --video FILE.mp4 or --frames DIR");
  }
}

// The frames of a video and its MP4 segments.
struct FramePlan {
  long frames = 0;
  int per_segment = 0;  // frames per MP4 segment, each from a keyframe
  int segments = 0;
  VideoSettings settings;
};

FramePlan PlanFrames(const VideoJob& job) {
  FramePlan plan;
  plan.frames = std::lround(job.duration * job.fps * job.slowdown);
  if (plan.frames < 1) {
    throw RenderError("--duration x --fps x --slowdown gives no frame");
  }
  plan.per_segment =
      job.segment_frames > 0
          ? job.segment_frames
          : std::max(1, static_cast<int>(std::lround(2 * job.fps)));
  plan.segments =
      static_cast<int>((plan.frames + plan.per_segment - 1) / plan.per_segment);
  plan.settings = {job.common.size.width, job.common.size.height, job.fps,
                   job.crf, plan.per_segment};
  return plan;
}

// The MP4's segments and/or the PNG folder, and what an interrupted run of
// the same frames left in them.
struct Outputs {
  std::optional<VideoParts> parts;
  std::optional<FramesFolder> folder;
  int complete = 0;     // segments in the parts folder
  long video_from = 0;  // the first frame the MP4 still needs

  // Frame k goes into the folder by this run.
  bool Png(long k) const { return folder && !folder->Kept(k); }
};

// Outputs first: a bad path fails before the simulation runs.
void OpenOutputs(const VideoJob& job, const FramePlan& plan, Outputs& out) {
  if (!job.video.empty()) {
    CheckVideoSettings(job.video, plan.settings);
    out.parts.emplace(job.video);
  }
  if (!job.frames.empty()) out.folder.emplace(job.frames);
}

// The whole simulation first: the instants of every frame, then one camera
// fit and one arrow scale for all of them.
std::vector<Instant> RecordInstants(Session& s, const VideoJob& job,
                                    long frames) {
  std::vector<double> times;
  for (long k = 0; k < frames; ++k) {
    times.push_back(job.common.start + k / (job.fps * job.slowdown));
  }
  std::vector<Instant> instants = s.recorder.Record(times);
  s.Prepare(instants);
  return instants;
}

// Keeps what an interrupted run of the same frames completed (the MP4's
// complete segments, the PNG frames written); otherwise starts afresh.
void Resume(const Digest& frames_digest, const VideoJob& job,
            const FramePlan& plan, Outputs& out) {
  out.video_from = plan.frames;
  if (out.parts) {
    Digest video_digest = frames_digest;
    video_digest.Text("mp4").Int(job.crf).Int(plan.per_segment);
    out.complete = out.parts->Begin(video_digest.Hex());
    out.video_from = static_cast<long>(out.complete) * plan.per_segment;
  }
  if (out.folder) out.folder->Begin(frames_digest.Hex());
}

// Adds frame k to its MP4 segment: opened at the first of its frames this
// run draws, closed (complete) after its last.
void AddToVideo(const Image& frame, long k, const FramePlan& plan, Outputs& out,
                std::unique_ptr<VideoWriter>& segment) {
  if (!segment) {
    segment = std::make_unique<VideoWriter>(
        out.parts->Segment(static_cast<int>(k / plan.per_segment)),
        plan.settings);
  }
  segment->Add(frame);
  if ((k + 1) % plan.per_segment == 0 || k + 1 == plan.frames) {
    segment->Close();
    segment.reset();
    ++out.complete;
  }
}

std::string InterruptedMessage(const VideoJob& job, const FramePlan& plan,
                               const Outputs& out) {
  std::string kept;
  if (out.parts) {
    kept = std::to_string(out.complete) + " of " +
           std::to_string(plan.segments) + " segments of " + job.video +
           " are in " + out.parts->dir();
  }
  if (out.folder) {
    kept += (kept.empty() ? "" : " and ") + std::string("the frames ") +
            "written are in " + job.frames;
  }
  return "interrupted: " + kept + "; the same command resumes from there";
}

// Draws the `total` frames this run needs into the MP4 segments and the
// folder; throws RenderInterrupted when stopped before the last.
void RenderFrames(Session& s, const std::vector<Instant>& instants,
                  const VideoJob& job, const FramePlan& plan, long total,
                  Outputs& out) {
  const std::vector<Caption> legend = s.LegendCaption(instants);
  std::unique_ptr<VideoWriter> segment;
  long done = 0;
  for (long k = 0; k < plan.frames; ++k) {
    const bool png = out.Png(k);
    if (k < out.video_from && !png) continue;
    std::vector<Caption> captions = legend;
    captions.push_back(
        {mjGRID_TOPLEFT, "t", Fixed(instants[k].time, 3) + " s", false});
    const Image frame = DrawInstant(*s.renderer, s.camera, s.recorder,
                                    instants[k], s.scratch, s.style, captions);
    if (k >= out.video_from) AddToVideo(frame, k, plan, out, segment);
    if (png) WritePng(frame, out.folder->Frame(k), "--frames");
    ++done;
    if (job.on_frame) job.on_frame(done, total);
    const bool stop =
        (job.stop_after_frames >= 0 && done >= job.stop_after_frames) ||
        (job.stop_requested && job.stop_requested());
    // The segment in progress goes with its writer; the rest stays.
    if (stop && done < total) {
      throw RenderInterrupted(InterruptedMessage(job, plan, out));
    }
  }
}

}  // namespace

VideoStats RenderVideo(Simulation& sim, const VideoJob& job) {
  CheckJob(job);
  const FramePlan plan = PlanFrames(job);
  Outputs out;
  OpenOutputs(job, plan, out);
  Session s(sim, job.common, 0);
  VideoStats stats;
  stats.frames = plan.frames;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Instant> instants = RecordInstants(s, job, plan.frames);
  const auto t1 = std::chrono::steady_clock::now();
  stats.simulate_seconds = std::chrono::duration<double>(t1 - t0).count();

  Resume(FramesDigest(job, s, instants), job, plan, out);
  long total = 0;  // frames this run renders
  for (long k = 0; k < plan.frames; ++k) {
    total += k >= out.video_from || out.Png(k);
  }
  stats.resumed_frames = plan.frames - total;
  RenderFrames(s, instants, job, plan, total, out);
  if (out.parts) {
    JoinVideos(out.parts->Segments(plan.segments), job.video, job.fps);
    out.parts->Remove();
  }
  if (out.folder) out.folder->Finish();
  stats.render_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1)
          .count();
  return stats;
}

}  // namespace finwing::render
