// The --out folder of a finished finwing sweep (or finwing merge) read back:
// its sweep.json, once grid.csv is there too.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace finwing::sweep {

// DIR/sweep.json with `keys` present (DIR/grid.csv must exist too);
// ConfigError naming the file otherwise.
nlohmann::json ReadSweepMeta(const std::string& dir,
                             const std::vector<std::string>& keys);

}  // namespace finwing::sweep
