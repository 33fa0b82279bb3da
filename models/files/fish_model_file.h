// `finwing model fish` as one call: the morphology of a preset or a TOML
// file with overrides, its MJCF model checked by loading it (plugins
// included), written to stdout or to a file with generated visual meshes
// beside it.
#pragma once

#include <string>
#include <vector>

#include "models/files/model_file.h"
#include "plugins/config/request_keys.h"

namespace finwing::fish {

// The keys are declared once, in FishModelKeys(); `set` and `gait` are the
// morphology's and the gait's own keys.
struct FishModelRequest {
  std::string preset = "text";   // a name Preset() knows; the default name
  std::string morphology_file;   // TOML morphology; empty: the preset's
  std::vector<std::string> set;  // key=value overrides of the morphology
  // The model's default gait, key=value; empty: FishModelOptions::gait.
  std::vector<std::string> gait;
  bool added_mass = true;          // false: the AM switch off (App. D.1)
  bool downwash = true;            // false: the DW switch off (App. D.1)
  bool foil_sensors = true;        // false: no finwing.foil_sensor
  std::string name;                // model name; empty: the preset
  double timestep = 1e-3;          // [s]
  std::string integrator = "RK4";  // IntegratorNames()
  // A streamlined body and a swept, tapered NACA 0012 caudal fin as
  // meshes/NAME_body.obj and NAME_fin.obj beside the file; only the look
  // changes, the physics is the morphology's.
  bool meshes = true;
  std::string out;  // the file; empty or "-": stdout
};

// The keys of `finwing model fish` and finwing.fish.
const RequestKeys<FishModelRequest>& FishModelKeys();

// Writes the model the request asks for, whole or not at all (a model that
// fails to load leaves no file and no mesh). Throws ConfigError naming the
// key of a bad request, SimulationError if the model does not load,
// std::runtime_error if a file cannot be written.
mjcf::WrittenModel WriteFishModel(const FishModelRequest& request);

}  // namespace finwing::fish
