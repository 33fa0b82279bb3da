// PNG plots through matplotlib: the plotting scripts live in scripts/plots/
// (share/finwing/plots when installed; output/paths.h finds them).
#pragma once

#include <string>
#include <vector>

namespace finwing::output {

// Runs the plotting script `script` with `args` under PythonProgram().
// Throws std::runtime_error if it fails.
void RunPlot(const std::string& script, const std::vector<std::string>& args);

}  // namespace finwing::output
