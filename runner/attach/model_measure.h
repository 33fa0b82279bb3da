// Foils and buoyancy measured on a compiled model (the input, before
// anything is added): the bodies' geoms in their body frames at qpos0.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "runner/attach/attach.h"

namespace finwing::attach {

// Geom `g` of `m` in its body's frame.
Geom ReadGeom(const mjModel* m, int g);

// The foils of `spec` on `m`, with kinematics of qpos0 in `d`: upstream
// first (the largest p_WQ . forward first) when spec.forward_W is given,
// else in the spec's order. Throws ConfigError naming `model_path`, the body
// and the key.
std::vector<AttachedFoil> MeasureFoils(const mjModel* m, const mjData* d,
                                       const AttachSpec& spec,
                                       const std::string& model_path);

// The buoyancy of each body of spec.buoyancy: the volume of its geoms and
// their volume-weighted centroid, unless given.
std::vector<AttachedBuoyancy> MeasureBuoyancy(const mjModel* m,
                                              const AttachSpec& spec,
                                              const std::string& model_path);

}  // namespace finwing::attach
