// What Render() and its bench share: a request's common job, and the model
// loaded and started for it. Internal to render/.
#pragma once

#include <memory>
#include <string>

#include "plugins/host/simulation.h"
#include "render/jobs.h"
#include "render/request.h"

namespace finwing::render {

// Size, camera, overlays and start of `r`; throws RenderError for a
// malformed --size or --camera.
CommonJob CommonJobOf(const RenderRequest& r);

// A loaded model at the initial state of start_model and the period of its
// motion: --period, else start_model's.
struct StartedModel {
  std::unique_ptr<Simulation> sim;
  double period = 0;
};
// Throws RenderError, before any simulation, for a --size beyond the
// model's off-screen buffer.
StartedModel LoadAndStart(const RenderRequest& r, double simulated);

// Times an 8-panel montage and a video following the root body; the
// figures as finwing render --bench prints them.
std::string RenderBench(const RenderRequest& r);

}  // namespace finwing::render
