#include "runner/optimize/grid_table.h"

#include <fstream>

#include "plugins/config/config.h"
#include "runner/sweep/sweep_folder.h"

namespace finwing::optimize {
namespace {

// Splits one CSV line (quoted fields allowed).
std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

}  // namespace

int GridTable::Column(const std::string& name) const {
  for (size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] == name) return static_cast<int>(c);
  }
  return -1;
}

const std::vector<double> GridTable::Values(const std::string& name) const {
  const int c = Column(name);
  if (c < 0) {
    throw ConfigError(dir + "/grid.csv: no column '" + name + "'");
  }
  std::vector<double> v;
  v.reserve(rows.size());
  for (const auto& r : rows) v.push_back(r[c]);
  return v;
}

GridTable ReadGridTable(const std::string& dir) {
  GridTable t;
  t.dir = dir;
  const std::string csv_path = dir + "/grid.csv";
  t.meta = sweep::ReadSweepMeta(dir, {"axes", "experiment"});
  try {
    for (const auto& a : t.meta.at("axes")) {
      t.axes.push_back(a.at("key").get<std::string>());
    }
  } catch (const std::exception& e) {
    throw ConfigError(dir + "/sweep.json: bad axes (" + e.what() + ")");
  }
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);
  const auto header = SplitCsv(line);
  if (header.size() < 3 || header[0] != "index" ||
      header[header.size() - 2] != "status" || header.back() != "reason") {
    throw ConfigError(csv_path +
                      ":1: expected the header index,...,status,"
                      "reason of finwing sweep");
  }
  t.columns.assign(header.begin(), header.end() - 2);
  size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    const auto fields = SplitCsv(line);
    if (fields.size() != header.size()) {
      throw ConfigError(csv_path + ":" + std::to_string(number) + ": " +
                        std::to_string(fields.size()) + " fields, expected " +
                        std::to_string(header.size()));
    }
    std::vector<double> row;
    for (size_t c = 0; c < t.columns.size(); ++c) {
      const std::string& f = fields[c];
      if (f == "nan" || f.empty()) {
        row.push_back(std::nan(""));
        continue;
      }
      try {
        size_t used = 0;
        row.push_back(std::stod(f, &used));
        if (used != f.size()) throw std::invalid_argument(f);
      } catch (const std::exception&) {
        throw ConfigError(csv_path + ":" + std::to_string(number) +
                          ": column '" + t.columns[c] +
                          "': expected a number, got '" + f + "'");
      }
    }
    t.rows.push_back(std::move(row));
    t.status.push_back(fields[header.size() - 2]);
  }
  if (t.rows.empty()) throw ConfigError(csv_path + ": no rows");
  return t;
}

}  // namespace finwing::optimize
