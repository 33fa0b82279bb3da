// A CSV file with a header line as rows of column -> text (test helper).
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace finwing::test {

using CsvRow = std::map<std::string, std::string>;

inline std::vector<CsvRow> ReadCsvRows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  std::vector<CsvRow> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    CsvRow row;
    for (const auto& h : header) std::getline(ss, row[h], ',');
    rows.push_back(row);
  }
  return rows;
}

}  // namespace finwing::test
