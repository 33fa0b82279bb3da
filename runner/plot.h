// PNG plots through Debian's python3-matplotlib: the plotting scripts live in
// scripts/plots/ (share/finwing/plots when installed).
#pragma once

#include <string>
#include <vector>

namespace finwing::cli {

// Runs scripts/plots/<script> with `args` under /usr/bin/python3 (or
// $FINWING_PYTHON). Throws std::runtime_error if it fails.
void RunPlot(const std::string& script, const std::vector<std::string>& args);

}  // namespace finwing::cli
