// The append-only journal of finished grid points (see grid_runner.h):
// checksummed lines, so that a line cut by SIGKILL is recognised and dropped.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runner/sweep/grid_runner.h"

namespace finwing::sweep {

uint32_t Crc32(const std::string& bytes);

// Encodes a finished point as one journal line (with the trailing newline).
std::string EncodeJournalLine(const GridRow& row);
// Decodes a journal line (without the newline); nullopt when the checksum or
// the number of fields does not match.
std::optional<GridRow> DecodeJournalLine(const std::string& line,
                                         size_t columns);

class Journal {
 public:
  // Opens `path`, creating it with a header naming `fingerprint` and
  // `columns` if it does not exist; otherwise checks the header (throws
  // ConfigError for another fingerprint or other columns), reads the valid
  // lines and cuts a torn last line.
  Journal(const std::string& path, const std::string& fingerprint,
          const std::vector<std::string>& columns);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  // Rows read back, by index (the first valid line of each index counts).
  const std::map<size_t, GridRow>& rows() const { return rows_; }
  // Appends one encoded line in a single write and records its row.
  void Append(const GridRow& row, const std::string& line);
  void Sync();

 private:
  std::string path_;
  int fd_ = -1;
  std::map<size_t, GridRow> rows_;
};

}  // namespace finwing::sweep
