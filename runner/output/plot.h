// PNG plots through Debian's python3-matplotlib: the plotting scripts live in
// scripts/plots/ (share/finwing/plots when installed).
#pragma once

#include <string>
#include <vector>

namespace finwing::output {

// Runs scripts/plots/<script> with `args` under the project's Python,
// .venv/bin/python (or $FINWING_PYTHON). Throws std::runtime_error if it fails.
void RunPlot(const std::string& script, const std::vector<std::string>& args);

}  // namespace finwing::output
