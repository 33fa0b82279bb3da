// What every job of jobs.h shares: the recorded instants, their arrow
// scales and camera fit, and a renderer for them. Internal to render/.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "plugins/host/simulation.h"
#include "render/camera.h"
#include "render/draw.h"
#include "render/jobs.h"
#include "render/recorder.h"
#include "render/renderer.h"

namespace finwing::render {

struct Session {
  // `copies`: instants drawn into one image (a strobe's), 0 otherwise.
  Session(Simulation& sim, const CommonJob& job, int copies);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Chooses the arrow scales and fits the camera to `instants`.
  void Prepare(const std::vector<Instant>& instants);
  // The legend of what the instants show: the quantities the foils gave
  // and the trail when the nose moved.
  // `vectors` false: the image draws no arrows (a strobe image).
  std::vector<Caption> LegendCaption(const std::vector<Instant>& instants,
                                     bool vectors = true);

  Simulation& sim;
  const CommonJob& job;
  Recorder recorder;
  Camera camera;
  mjData* scratch;
  std::unique_ptr<Renderer> renderer;
  Style style;
};

// `x` with `digits` decimals.
std::string Fixed(double x, int digits);

}  // namespace finwing::render
