// Runs a simulation and keeps what is needed to draw chosen instants again
// later: the state (qpos, mocap), the foil quantities of the overlays and the
// nose's path. Rendering after the run lets one arrow scale and one camera
// fit serve every frame of a montage, a strobe image or a video.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "plugins/host/simulation.h"
#include "render/overlay.h"

namespace finwing::render {

struct Instant {
  double time = 0;  // [s]
  std::vector<mjtNum> qpos, mocap_pos, mocap_quat;
  std::vector<VectorSample> vectors;
  double relative_speed = 0;  // largest |v_rel| of the foils [m/s]
  size_t trail_end = 0;       // trail points recorded up to this instant
  // Where a strobe number goes: the last foil's trailing edge, or the last
  // body's origin when the model has no foils.
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();
  // Unit direction pointing on beyond the tip: the last foil's -b1 (from
  // the leading to the trailing edge), or zero without foils.
  Eigen::Vector3d beyond_tip = Eigen::Vector3d::Zero();
};

struct TrailPoint {
  double time;
  Eigen::Vector3d p_W;  // root body origin (the nose)
};

class Recorder {
 public:
  Recorder(Simulation& sim, const OverlayOptions& options);

  // Steps the simulation to each of `times` [s] (increasing) and records an
  // Instant there; a time is reached at the step closest to it. `progress`
  // (may be empty) is called with the number of instants recorded.
  std::vector<Instant> Record(const std::vector<double>& times,
                              const std::function<void(size_t)>& progress = {});
  // Steps to `time` without recording instants (the trail is kept).
  void Advance(double time);

  // Poses `scratch` (an mjData of the same model) at `instant`: kinematics,
  // centres of mass and cameras, which is all a scene needs.
  void Restore(const Instant& instant, mjData* scratch) const;
  // The nose's path up to `instant`, over the last `seconds` (0: all),
  // thinned to at most `max_points`.
  std::vector<Eigen::Vector3d> TrailAt(const Instant& instant, double seconds,
                                       size_t max_points) const;
  // Every point of the nose's path recorded so far.
  const std::vector<TrailPoint>& trail() const { return trail_; }

 private:
  void StepTo(double time);
  Instant Capture();

  Simulation& sim_;
  OverlayOptions options_;
  std::vector<TrailPoint> trail_;
};

}  // namespace finwing::render
