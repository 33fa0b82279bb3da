#include "runner/sweep/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "plugins/config/number_text.h"

namespace finwing::sweep {
namespace {

constexpr const char* kMagic = "# finwing grid journal v1";

std::array<uint32_t, 256> MakeCrcTable() {
  std::array<uint32_t, 256> table{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}

std::string Hex32(uint32_t v) {
  char buf[9];
  std::snprintf(buf, sizeof(buf), "%08x", v);
  return buf;
}

std::vector<std::string> SplitTabs(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t tab = s.find('\t', start);
    out.push_back(s.substr(start, tab - start));
    if (tab == std::string::npos) break;
    start = tab + 1;
  }
  return out;
}

// Appends the checksum of `body` and the newline.
std::string Seal(const std::string& body) {
  return body + "\t" + Hex32(Crc32(body)) + "\n";
}

// The body of a sealed line (without newline) if its checksum matches.
std::optional<std::string> Unseal(const std::string& line) {
  const size_t tab = line.rfind('\t');
  if (tab == std::string::npos || line.size() - tab - 1 != 8) return {};
  const std::string body = line.substr(0, tab);
  if (Hex32(Crc32(body)) != line.substr(tab + 1)) return {};
  return body;
}

std::string HeaderBody(const std::string& fingerprint,
                       const std::vector<std::string>& columns) {
  std::string cols;
  for (const auto& c : columns) cols += (cols.empty() ? "" : ",") + c;
  return std::string(kMagic) + "\tfingerprint=" + fingerprint +
         "\tcolumns=" + cols;
}

}  // namespace

uint32_t Crc32(const std::string& bytes) {
  static const auto table = MakeCrcTable();
  uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) c = table[(c ^ b) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::string EncodeJournalLine(const GridRow& row) {
  std::string body = std::to_string(row.index) + "\t" + row.result.status;
  for (double v : row.result.values) body += "\t" + FormatNumber(v);
  std::string reason = row.result.reason;
  for (char& c : reason) {
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  }
  body += "\t" + reason;
  return Seal(body);
}

std::optional<GridRow> DecodeJournalLine(const std::string& line,
                                         size_t columns) {
  const auto body = Unseal(line);
  if (!body) return {};
  const auto fields = SplitTabs(*body);
  if (fields.size() != columns + 3) return {};
  GridRow row;
  try {
    size_t used = 0;
    row.index = std::stoull(fields[0], &used);
    if (used != fields[0].size()) return {};
    row.result.status = fields[1];
    for (size_t c = 0; c < columns; ++c) {
      const std::string& f = fields[2 + c];
      if (f == "nan") {
        row.result.values.push_back(std::nan(""));
      } else {
        row.result.values.push_back(std::stod(f, &used));
        if (used != f.size()) return {};
      }
    }
  } catch (const std::exception&) {
    return {};
  }
  row.result.reason = fields.back();
  if (row.result.status.empty()) return {};
  return row;
}

Journal::Journal(const std::string& path, const std::string& fingerprint,
                 const std::vector<std::string>& columns)
    : path_(path) {
  const std::string header = HeaderBody(fingerprint, columns);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    assets::WriteFileAtomically(path, Seal(header));
  } else {
    const std::string text = assets::ReadFile(path);
    const size_t first = text.find('\n');
    const auto got = Unseal(text.substr(0, first));
    if (!got || got->rfind(kMagic, 0) != 0) {
      throw ConfigError(path +
                        ": not a finwing grid journal (its first line "
                        "is damaged); move it away or choose another --out");
    }
    if (*got != header) {
      throw ConfigError(
          path +
          ": this folder holds a sweep of another experiment or with "
          "other settings (the journal's fingerprint or columns "
          "differ); choose another --out or delete the folder to start "
          "afresh");
    }
    size_t pos = first + 1;
    size_t good_end = pos;
    while (pos < text.size()) {
      const size_t nl = text.find('\n', pos);
      if (nl == std::string::npos) break;  // torn last line: cut below
      const auto row =
          DecodeJournalLine(text.substr(pos, nl - pos), columns.size());
      if (row) rows_.emplace(row->index, *row);
      pos = nl + 1;
      good_end = pos;
    }
    if (good_end < text.size()) {
      if (::truncate(path.c_str(), static_cast<off_t>(good_end)) != 0) {
        throw std::runtime_error(
            path + ": cannot cut the torn last line: " + std::strerror(errno));
      }
    }
  }
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) {
    throw std::runtime_error(
        path +
        ": cannot open the journal for appending: " + std::strerror(errno));
  }
}

Journal::~Journal() {
  if (fd_ >= 0) {
    ::fsync(fd_);
    ::close(fd_);
  }
}

void Journal::Append(const GridRow& row, const std::string& line) {
  size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(path_ +
                               ": write failed: " + std::strerror(errno));
    }
    done += static_cast<size_t>(n);
  }
  rows_.emplace(row.index, row);
}

void Journal::Sync() {
  if (fd_ >= 0) ::fsync(fd_);
}

}  // namespace finwing::sweep
