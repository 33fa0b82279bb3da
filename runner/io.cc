#include "runner/io.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace finwing::cli {
namespace fs = std::filesystem;

AtomicFile::AtomicFile(const std::string& path)
    : path_(path), tmp_(path + ".tmp." + std::to_string(::getpid())) {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    throw std::runtime_error(path +
                             ": cannot write the file (check that the "
                             "folder exists and is writable)");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::Commit() {
  out_.flush();
  if (!out_) throw std::runtime_error(path_ + ": write failed (disk full?)");
  out_.close();
  std::error_code ec;
  fs::rename(tmp_, path_, ec);
  if (ec) {
    std::remove(tmp_.c_str());
    throw std::runtime_error(path_ +
                             ": cannot rename into place: " + ec.message());
  }
  committed_ = true;
}

void WriteFileAtomic(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.stream() << content;
  f.Commit();
}

void EnsureOutputDir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw std::runtime_error(dir + ": cannot create the output folder" +
                             (ec ? " (" + ec.message() + ")" : ""));
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw std::runtime_error(dir + ": the output folder is not writable");
  }
}

OutputFolder::OutputFolder(const std::string& dir) {
  std::error_code ec;
  for (fs::path p = fs::path(dir).lexically_normal();
       !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created_.insert(created_.begin(), p.string());
    if (p == p.parent_path()) break;
  }
  EnsureOutputDir(dir);
}

OutputFolder::~OutputFolder() {
  if (keep_) return;
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) {
    std::error_code ec;
    if (!fs::remove(*it, ec)) break;  // not empty (or gone): leave it
  }
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the file");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace finwing::cli
