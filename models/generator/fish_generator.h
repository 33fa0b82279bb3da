// Writes the MJCF model of a multi-link fish from its morphology: planar
// joints on the root (slide x, slide y, hinge z at the nose), hinges between
// links, the instances of finwing's engine plugins (medium, foils, dampers,
// downwash, added mass, gait servo) in <extension>, the gait servo's plugin
// actuators on the peduncle and fin joints, and sensors. The morphology is
// kept as metadata in <custom><text name="finwing:morphology">. Any MuJoCo
// program loads the file once it has loaded finwing's plugin library.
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
  // One finwing.foil_sensor per foil, "FOIL_forces" (docs/plugins.md);
  // false leaves them out.
  bool foil_sensors = true;
  // A comment placed at the top of the file (e.g. the command that made it);
  // written with mjcf::CommentText, so "--" is allowed.
  std::string comment;
};

std::string FishMjcf(const Morphology& morphology,
                     const FishModelOptions& options);

// Joint, body and foil names used by the generator.
std::string PeduncleName(int i);  // "ped1", ...
std::string FinName(int i);       // "fin1", ...

}  // namespace finwing::fish
