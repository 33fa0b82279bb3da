// Writes the MJCF model of a multi-link fish from its morphology: planar
// joints on the root (slide x, slide y, hinge z at the nose), hinges between
// links, the foil / downwash / added-mass / gait-servo plugins configured in
// <custom>, motor actuators and sensors. The file loads in stock MuJoCo.
#pragma once

#include <string>

#include "models/generator/morphology.h"

namespace finwing::fish {

struct FishModelOptions {
  std::string name = "fish";
  double timestep = 1e-3;          // [s]
  std::string integrator = "RK4";  // RK4 | Euler
  // Gait keys of the servo (plugins/gait/gait.h), the model's default gait.
  std::string gait = "omega_hz=15 amp_deg=30 phase_deg=90 mean_deg=0";
  // Visual mesh files (OBJ) for the body and the fins, relative to the model
  // file; empty: primitive geoms.
  std::string body_mesh;
  std::string fin_mesh;
  // A comment placed at the top of the file (e.g. the command that made it).
  std::string comment;
};

std::string FishMjcf(const Morphology& morphology,
                     const FishModelOptions& options);

// Joint, body and foil names used by the generator.
std::string PeduncleName(int i);  // "ped1", ...
std::string FinName(int i);       // "fin1", ...

}  // namespace finwing::fish
