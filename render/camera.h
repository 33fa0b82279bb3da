// The cameras of `finwing render`: a top view of a planar swimmer fitted to
// the instants shown, a top view that follows a body, MuJoCo's free camera,
// and the model's own cameras by name.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <optional>
#include <string>

namespace finwing::render {

struct CameraSpec {
  enum class Kind {
    kTop,    // looks down -z (x right, y up), fixed, fitted to the instants
    kTrack,  // looks at a body's subtree centre of mass at every instant
    kFree,   // MuJoCo's default free camera (model centre and extent)
    kFixed,  // a <camera> of the model, by name
  };
  Kind kind = Kind::kTop;
  std::string name;  // kTrack: body (empty: the root body); kFixed: camera
  // Overrides for kTop, kTrack and kFree: distance [m], angles [deg].
  std::optional<double> distance;
  std::optional<double> azimuth_deg;
  std::optional<double> elevation_deg;
};

// "top", "free", "track", "track:BODY", "fixed:NAME" or a model camera NAME.
CameraSpec ParseCameraSpec(const std::string& text);

// An axis-aligned box in the world frame, grown point by point.
struct Bounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e300);
  bool empty() const { return lo.x() > hi.x(); }
  void Add(const Eigen::Vector3d& p, double radius = 0);
};

// The world-space box of every geom of `d` (after mj_kinematics), for
// fitting the top view.
void AddGeomBounds(const mjModel* m, const mjData* d, Bounds& bounds);

// A camera resolved against one model. Throws RenderError for a camera or
// body the model does not have, listing the ones it has.
class Camera {
 public:
  Camera(const mjModel* m, const CameraSpec& spec);
  // Fits the top view to `bounds` (what all instants cover) for images of
  // the given aspect ratio (width / height).
  void Fit(const Bounds& bounds, double aspect);
  // The MuJoCo camera for the state in `d` (after mj_comPos for tracking).
  mjvCamera For(const mjData* d) const;
  const CameraSpec& spec() const { return spec_; }
  // The camera before tracking (azimuth, elevation, distance, fit).
  const mjvCamera& base() const { return base_; }
  // Telephoto factor: the top views stand this many times farther away
  // with a field of view as many times narrower, which is close to an
  // orthographic view (overlays lifted above the bodies stay where they act).
  double zoom() const { return zoom_; }

 private:
  const mjModel* m_;
  CameraSpec spec_;
  int body_ = -1;
  double zoom_ = 1;
  mjvCamera base_{};
};

}  // namespace finwing::render
