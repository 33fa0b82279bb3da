#include "render/recorder.h"

#include <algorithm>

#include "plugins/foil/foil_plugin.h"

namespace finwing::render {

Recorder::Recorder(Simulation& sim, const OverlayOptions& options)
    : sim_(sim), options_(options) {}

void Recorder::StepTo(double time) {
  const mjModel* m = sim_.model();
  mjData* d = sim_.data();
  while (d->time + 0.5 * m->opt.timestep < time) {
    sim_.Step();
    if (m->nbody > 1) {
      trail_.push_back({d->time, Eigen::Map<Eigen::Vector3d>(d->xpos + 3)});
    }
  }
}

void Recorder::Advance(double time) { StepTo(time); }

Instant Recorder::Capture() {
  const mjModel* m = sim_.model();
  mjData* d = sim_.data();
  // The plugins keep what their last evaluation computed, which inside a
  // Runge-Kutta step is an intermediate stage; a forward pass at the
  // recorded state makes the arrows belong to the pose drawn.
  sim_.Forward(false);
  Instant in;
  in.time = d->time;
  in.qpos.assign(d->qpos, d->qpos + m->nq);
  in.mocap_pos.assign(d->mocap_pos, d->mocap_pos + 3 * m->nmocap);
  in.mocap_quat.assign(d->mocap_quat, d->mocap_quat + 4 * m->nmocap);
  in.vectors = SampleFoils(sim_.plugins(), options_);
  in.relative_speed = RelativeSpeed(sim_.plugins());
  if (m->nbody > 1 && (trail_.empty() || trail_.back().time < d->time)) {
    trail_.push_back({d->time, Eigen::Map<Eigen::Vector3d>(d->xpos + 3)});
  }
  in.trail_end = trail_.size();
  const auto foils = sim_.plugins().All<FoilPlugin>();
  if (!foils.empty()) {
    const FoilPlugin::State& s = foils.back()->state();
    // The quarter-chord point is a quarter chord behind the leading edge, so
    // the trailing edge is three quarters behind it along -b1.
    in.tip = s.p_qc - 0.75 * foils.back()->section().chord * s.b1;
    in.beyond_tip = -s.b1.normalized();
  } else {
    in.tip = Eigen::Map<Eigen::Vector3d>(d->xpos + 3 * (m->nbody - 1));
  }
  return in;
}

std::vector<Instant> Recorder::Record(
    const std::vector<double>& times,
    const std::function<void(size_t)>& progress) {
  std::vector<Instant> out;
  out.reserve(times.size());
  for (double t : times) {
    StepTo(t);
    out.push_back(Capture());
    if (progress) progress(out.size());
  }
  return out;
}

void Recorder::Restore(const Instant& instant, mjData* scratch) const {
  const mjModel* m = sim_.model();
  std::copy(instant.qpos.begin(), instant.qpos.end(), scratch->qpos);
  std::copy(instant.mocap_pos.begin(), instant.mocap_pos.end(),
            scratch->mocap_pos);
  std::copy(instant.mocap_quat.begin(), instant.mocap_quat.end(),
            scratch->mocap_quat);
  scratch->time = instant.time;
  mj_kinematics(m, scratch);
  mj_comPos(m, scratch);
  mj_camlight(m, scratch);
}

std::vector<Eigen::Vector3d> Recorder::TrailAt(const Instant& instant,
                                               double seconds,
                                               size_t max_points) const {
  const size_t end = std::min(instant.trail_end, trail_.size());
  size_t begin = 0;
  if (seconds > 0) {
    while (begin < end && trail_[begin].time < instant.time - seconds) ++begin;
  }
  std::vector<Eigen::Vector3d> out;
  if (end <= begin || max_points < 2) return out;
  const size_t n = end - begin;
  const size_t stride = (n + max_points - 2) / (max_points - 1);
  for (size_t i = begin; i < end; i += std::max<size_t>(stride, 1)) {
    out.push_back(trail_[i].p_W);
  }
  if ((end - 1 - begin) % std::max<size_t>(stride, 1) != 0) {
    out.push_back(trail_[end - 1].p_W);
  }
  return out;
}

}  // namespace finwing::render
