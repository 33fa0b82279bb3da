// The same MJCF compiled for stock MuJoCo: finwing's engine plugins removed.
// mj_copyModel keeps a model's plugin instances (mj_step runs them), so a
// bare reference model has to be compiled from the text.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace finwing::run {

// Compiles MJCF text `xml` without the engine plugins named in `plugins`
// (e.g. "finwing.gait_servo"; empty: every plugin): their instances of
// <extension> go, their plugin actuators become plain motors (same names,
// gear and transmission, so actuatorfrc sensors stay valid) and bodies lose
// them. `label` names the text in messages; files it references are read
// relative to `base_dir`, as in Simulation::FromXml. The caller owns the
// model (mj_deleteModel, or a finwing::Simulation). Throws ConfigError.
mjModel* CompileWithoutPlugins(const std::string& xml, const std::string& label,
                               const std::string& base_dir = "",
                               const std::vector<std::string>& plugins = {});

}  // namespace finwing::run
