// Draws recorded instants: one instant with its overlays and captions, or a
// strobe image of several instants overlaid, fading with age and numbered
// (Fig. 3.13 of the dissertation).
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "plugins/host/plugin_set.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/overlay.h"
#include "render/recorder.h"
#include "render/renderer.h"

namespace finwing::render {

struct Caption {
  int gridpos = mjGRID_TOPLEFT;  // mjtGridPos
  std::string left, right;
  bool big = false;
};

struct Style {
  OverlayOptions overlays;
  Scales scales;
  double arrow_width = 0.005;  // shaft radius [m]
  double trail_width = 0.002;  // [m]
  // Added to every overlay point [m]: a view from above lifts the arrows
  // over the bodies, which would hide arrows drawn where they act.
  Eigen::Vector3d overlay_offset = Eigen::Vector3d::Zero();
};

// Arrow and trail widths and the longest arrow for a model, from its extent.
Style DefaultStyle(const mjModel* m, const OverlayOptions& overlays);
// The longest arrow [m] the automatic scales aim for: half the larger of
// the model's extent and its longest foil chord, so that arrows read at the
// size of the foils they act on.
double ArrowLength(const mjModel* m, const PluginSet& plugins);

// The offset that puts overlays just above `bounds` when `camera` looks
// down (elevation below -60 deg), zero otherwise. `instants` give the
// height of the points the overlays start from.
Eigen::Vector3d OverlayOffset(const Camera& camera, const Bounds& bounds,
                              const std::vector<Instant>& instants,
                              double width);
// The box every instant's geoms cover (for the top view's fit).
Bounds InstantsBounds(const mjModel* m, const Recorder& recorder,
                      const std::vector<Instant>& instants, mjData* scratch);

Image DrawInstant(Renderer& renderer, const Camera& camera,
                  const Recorder& recorder, const Instant& instant,
                  mjData* scratch, const Style& style,
                  const std::vector<Caption>& captions);

enum class StrobeFrame {
  kWorld,  // each instant where it was
  kBody,   // each instant moved so that its root body lies on the last one's
};

// The frame a strobe image uses by default: kBody when the root body moves
// freely (a free or slide joint of its own: a swimmer), kWorld otherwise.
StrobeFrame DefaultStrobeFrame(const mjModel* m);

Image DrawStrobe(Renderer& renderer, const Camera& camera,
                 const Recorder& recorder, const std::vector<Instant>& instants,
                 mjData* scratch, const Style& style, StrobeFrame frame,
                 const std::vector<Caption>& captions);

}  // namespace finwing::render
