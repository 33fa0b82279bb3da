// PNG figures drawn by the plotting scripts in runner/plots/ with Debian's
// /usr/bin/python3 and matplotlib. The data files are always written first;
// a missing python3 or matplotlib costs only the figure (a warning).
#pragma once

#include <string>
#include <vector>

namespace finwing::cli {

// Runs runner/plots/`script` with `args`; true when it exited 0. Prints a
// warning naming the script and the reason otherwise.
bool RunPlot(const std::string& script, const std::vector<std::string>& args);

}  // namespace finwing::cli
