// `finwing attach`: finwing's fluid forces on an MJCF model written by
// anyone: the medium, foils measured from the bodies' geoms, the gait servo,
// the downwash, the added mass and buoyancy (docs/attach.md).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "runner/attach/attach_spec.h"
#include "runner/attach/geometry.h"

namespace finwing::attach {

struct AttachedFoil {
  std::string body, geom, site, instance;
  std::string sensor;  // its finwing.foil_sensor and sensor; empty: none
  FoilFrame frame;     // in the body frame
};

struct AttachedBuoyancy {
  std::string body, instance;
  double volume = 0;                                // V [m^3]
  Eigen::Vector3d cob_B = Eigen::Vector3d::Zero();  // [m]
};

struct AttachResult {
  std::string xml;                  // the new MJCF, flat (includes resolved)
  std::vector<AttachedFoil> foils;  // upstream first
  std::vector<AttachedBuoyancy> buoyancy;
  std::vector<std::string> removed_actuators;
  double mujoco_density = 0, mujoco_viscosity = 0;  // the model's <option>
};

// Adds what `spec` asks to the model at `model_path`. The result loads in
// any MuJoCo program with finwing's plugin library; its asset folders are
// absolute, so it may be written anywhere. Throws ConfigError with one
// message naming the model or spec file, the body or joint and the key.
AttachResult Attach(const std::string& model_path, const AttachSpec& spec);

// What was measured and changed, one line each, for the command line.
void PrintReport(const AttachResult& result, std::ostream& os);

}  // namespace finwing::attach
