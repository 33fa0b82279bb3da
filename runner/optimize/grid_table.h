// A finished sweep read back: DIR/grid.csv (rows) and DIR/sweep.json
// (experiment, axes). Throws ConfigError naming the file and line.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace finwing::optimize {

// Moves of its strings and vectors do not throw.
// NOLINTNEXTLINE(bugprone-exception-escape)
struct GridTable {
  std::string dir;
  nlohmann::json meta;                        // sweep.json
  std::vector<std::string> axes;              // swept keys, in grid order
  std::vector<std::string> columns;           // numeric columns of grid.csv
  std::vector<std::vector<double>> rows;      // one per grid point
  std::vector<std::string> status;            // per row
  int Column(const std::string& name) const;  // -1 if absent
  // The column, or ConfigError naming the file.
  const std::vector<double> Values(const std::string& name) const;
};

GridTable ReadGridTable(const std::string& dir);

}  // namespace finwing::optimize
