// Force overlays: arrows for what the foil plugins last computed (lift blue,
// drag red, local flow grey as in Fig. 3.20 of the dissertation; downwash
// orange on request) and the nose's path as a trail, added to MuJoCo's
// scene as decor geoms. Forces are drawn at `force_scale` newtons per metre
// of arrow, velocities at `flow_scale` (m/s) per metre.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "plugins/host/plugin_set.h"
#include "render/renderer.h"

namespace finwing::render {

enum class Quantity { kLift, kDrag, kFlow, kDownwash };

// One arrow's worth of a foil quantity, world frame.
struct VectorSample {
  Quantity kind;
  Eigen::Vector3d origin;  // quarter-chord point [m]
  Eigen::Vector3d value;   // [N] for lift and drag, [m/s] for flow, downwash
};

struct OverlayOptions {
  bool forces = true;        // lift and drag
  bool flow = true;          // local flow (free stream + downwash)
  bool downwash = false;     // the downwash alone
  bool trail = true;         // the root body's (the nose's) path
  double force_scale = 0;    // [N/m], > 0; 0: chosen from the instants shown
  double flow_scale = 0;     // [(m/s)/m], > 0; 0: chosen likewise
  double trail_seconds = 0;  // [s] of path behind each instant; 0: all
};

struct Scales {
  double force = 1;  // [N/m]
  double flow = 1;   // [(m/s)/m]
};

// RGBA of each quantity.
const float* ColourOf(Quantity kind);
// The quantities `options` asks for, from every foil of `plugins`.
std::vector<VectorSample> SampleFoils(const PluginSet& plugins,
                                      const OverlayOptions& options);
// The largest relative flow speed |v_rel| any foil of `plugins` sees [m/s]:
// the reference for the flow arrows' scale.
double RelativeSpeed(const PluginSet& plugins);
// Scales that make the longest arrow over `all` at most `length` metres,
// rounded up to 1, 2 or 5 times a power of ten. The flow arrows are scaled
// by the largest of the local flows and `relative_speed` [m/s], so that the
// small downwash of a fish in still water stays small next to its speed.
// Explicit scales in `options` win.
Scales ChooseScales(const std::vector<const std::vector<VectorSample>*>& all,
                    double relative_speed, double length,
                    const OverlayOptions& options);
// Adds one arrow per sample (lift and drag from the quarter-chord point, flow
// arriving at it), moved by `offset` [m]; `width` is the shaft radius [m].
// Returns false when the scene ran out of geoms.
bool AddArrows(Renderer& renderer, const std::vector<VectorSample>& samples,
               const Scales& scales, double width,
               const Eigen::Vector3d& offset);
// Adds the polyline `points` + `offset` as capsules of radius `width` [m].
bool AddTrail(Renderer& renderer, const std::vector<Eigen::Vector3d>& points,
              double width, const Eigen::Vector3d& offset);
// What the overlays show and at which scale, one line each ("lift (blue),
// drag (red): 5 N/m", "flow (grey): 2 (m/s)/m", "nose path (green)"), for
// the quantities `shown` has and a trail when `trail` is true.
std::string Legend(const OverlayOptions& options, const Scales& scales,
                   const std::vector<VectorSample>& shown, bool trail);
// 1, 2 or 5 times a power of ten, >= x (x > 0).
double NiceCeil(double x);

}  // namespace finwing::render
