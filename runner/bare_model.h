// The same MJCF compiled for stock MuJoCo: finwing's engine plugins removed.
// mj_copyModel keeps a model's plugin instances (mj_step runs them), so a
// bare reference model has to be compiled from the text.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace finwing::cli {

// Compiles MJCF text `xml` without its engine plugins: the plugin instances
// of <extension> go, plugin actuators become plain motors (same names, gear
// and transmission, so actuatorfrc sensors stay valid) and bodies lose their
// passive plugins. `label` names the text in messages; files it references
// are read relative to `base_dir`, as in Simulation::FromXml. The caller
// owns the model (mj_deleteModel). Throws ConfigError.
mjModel* CompileWithoutPlugins(const std::string& xml, const std::string& label,
                               const std::string& base_dir = "");

}  // namespace finwing::cli
