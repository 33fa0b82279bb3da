#include "assets/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace finwing::assets {
namespace fs = std::filesystem;

OutputFile::OutputFile(std::string path, std::string what)
    : path_(std::move(path)), what_(std::move(what)) {
  if (path_.empty()) throw std::runtime_error(what_ + ": empty output path");
  struct stat st {};
  if (stat(path_.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw std::runtime_error(Where() +
                             ": is a directory, expected a file name");
  }
  std::vector<char> templ(path_.begin(), path_.end());
  const std::string suffix = ".tmp-XXXXXX";
  templ.insert(templ.end(), suffix.begin(), suffix.end());
  templ.push_back('\0');
  const int fd = mkstemp(templ.data());
  if (fd < 0) {
    // A table or JSON file (no role): say what to check.
    throw std::runtime_error(
        what_.empty()
            ? path_ +
                  ": cannot write the file (check that the folder "
                  "exists and is writable)"
            : Where() + ": cannot write there (" + std::strerror(errno) + ")");
  }
  // mkstemp makes the file 0600; give it the mode a plain creat() would.
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  close(fd);
  temp_path_ = templ.data();
}

OutputFile::~OutputFile() {
  if (committed_) return;
  out_.close();
  std::remove(temp_path_.c_str());
}

std::string OutputFile::Where() const {
  return what_.empty() ? path_ : what_ + " " + path_;
}

std::ofstream& OutputFile::stream() {
  if (!out_.is_open()) {
    out_.open(temp_path_, std::ios::binary | std::ios::trunc);
    if (!out_) {
      throw std::runtime_error(Where() + ": cannot write there (" +
                               std::strerror(errno) + ")");
    }
  }
  return out_;
}

void OutputFile::Flush() {
  if (!out_.is_open()) return;
  out_.flush();
  if (!out_) throw std::runtime_error(Where() + ": write failed (disk full?)");
}

void OutputFile::Commit() {
  if (out_.is_open()) {
    Flush();
    out_.close();
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    throw std::runtime_error(Where() + ": cannot rename " + temp_path_ +
                             " onto it (" + std::strerror(errno) + ")");
  }
  committed_ = true;
}

void OutputFile::WriteAndCommit(const std::string& bytes) {
  stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  Commit();
}

void WriteFileAtomically(const std::string& path, const std::string& bytes,
                         const std::string& what) {
  OutputFile(path, what).WriteAndCommit(bytes);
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

}  // namespace finwing::assets
