#include "render/session.h"

#include <algorithm>
#include <cstdio>

namespace finwing::render {
namespace {

// Scene geoms beyond the model's: arrows (up to four per foil), the trail
// and the strobe's copies and numbers.
int SceneGeoms(const mjModel* m, int copies) {
  return (m->ngeom + m->nsite + 8) * (copies + 1) + 1000;
}

}  // namespace

Session::Session(Simulation& sim, const CommonJob& job, int copies)
    : sim(sim),
      job(job),
      recorder(sim, job.overlays),
      camera(sim.model(), job.camera),
      scratch(mj_makeData(sim.model())) {
  // The renderer first: a size beyond the off-screen buffer fails before
  // any simulation.
  // cppcheck-suppress useInitializationList ; after the members it needs
  renderer =
      std::make_unique<Renderer>(sim.model(), job.size, job.samples,
                                 SceneGeoms(sim.model(), copies), job.shadows);
}

Session::~Session() { mj_deleteData(scratch); }

void Session::Prepare(const std::vector<Instant>& instants) {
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
      const bool force = v.kind == Quantity::kLift || v.kind == Quantity::kDrag;
      const Eigen::Vector3d arrow =
          v.value / (force ? style.scales.force : style.scales.flow);
      bounds.Add(v.origin);
      bounds.Add(v.kind == Quantity::kFlow ? Eigen::Vector3d(v.origin - arrow)
                                           : Eigen::Vector3d(v.origin + arrow));
    }
  }
  camera.Fit(bounds, static_cast<double>(job.size.width) / job.size.height);
  style.overlay_offset =
      OverlayOffset(camera, bounds, instants, style.arrow_width);
}

std::vector<Caption> Session::LegendCaption(
    const std::vector<Instant>& instants, bool vectors) {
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

std::string Fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, x);
  return buf;
}

}  // namespace finwing::render
