// Additions to a parsed MJCF (mjSpec) and to the text written from it:
// plugin instances, foil sites, the gait servo and its actuators, and
// absolute asset folders.
#pragma once

#include <mujoco/mujoco.h>

#include <map>
#include <string>
#include <vector>

#include "runner/attach/attach.h"

namespace finwing::attach {

// A plugin instance and its <config> keys.
struct PluginInstance {
  std::string plugin, name;
  std::map<std::string, std::string> config;
};

// Adds <extension> with the instances and their <config> keys, each foil's
// quarter-chord site (named in `foils`) to its body and its plugin sensor
// (when it has one), and one plugin actuator of the gait servo per joint of
// `servo_joints`, to MJCF text written from the spec. They go into the text,
// not the spec: MuJoCo's mjs_setPluginAttributes takes a std::map of the C++
// library libmujoco was built with (libc++ in the official wheel), not one of
// ours, and a spec with finwing instances but no keys does not compile. Throws
// ConfigError naming `where`.
std::string AddPlugins(const std::string& xml,
                       const std::vector<PluginInstance>& instances,
                       const std::vector<AttachedFoil>& foils,
                       const std::vector<std::string>& servo_joints,
                       const std::string& where);

// The gait servo's instance; removes the joints' own actuators (returns
// their names) or refuses them.
std::vector<std::string> PrepareGaitServo(
    mjSpec* s, const GaitSpec& gait, const std::string& model_path,
    std::vector<PluginInstance>* instances);

// Makes meshdir and texturedir absolute, from the model's folder.
void AbsoluteAssetDirs(mjSpec* s, const std::string& model_path);

}  // namespace finwing::attach
