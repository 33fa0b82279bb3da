#include "assets/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace finwing::assets {

OutputFile::OutputFile(std::string path, const std::string& what)
    : path_(std::move(path)), what_(what) {
  if (path_.empty()) throw std::runtime_error(what_ + ": empty output path");
  struct stat st {};
  if (stat(path_.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw std::runtime_error(what_ + " " + path_ +
                             ": is a directory, expected a file name");
  }
  std::vector<char> templ(path_.begin(), path_.end());
  const std::string suffix = ".tmp-XXXXXX";
  templ.insert(templ.end(), suffix.begin(), suffix.end());
  templ.push_back('\0');
  const int fd = mkstemp(templ.data());
  if (fd < 0) {
    throw std::runtime_error(what_ + " " + path_ + ": cannot write there (" +
                             std::strerror(errno) + ")");
  }
  // mkstemp makes the file 0600; give it the mode a plain creat() would.
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  close(fd);
  temp_path_ = templ.data();
}

OutputFile::~OutputFile() {
  if (!committed_) std::remove(temp_path_.c_str());
}

void OutputFile::Commit() {
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    throw std::runtime_error(what_ + " " + path_ + ": cannot rename " +
                             temp_path_ + " onto it (" + std::strerror(errno) +
                             ")");
  }
  committed_ = true;
}

void OutputFile::WriteAndCommit(const std::string& bytes) {
  std::FILE* f = std::fopen(temp_path_.c_str(), "wb");
  if (!f) {
    throw std::runtime_error(what_ + " " + path_ + ": cannot write (" +
                             std::strerror(errno) + ")");
  }
  const size_t n = std::fwrite(bytes.data(), 1, bytes.size(), f);
  const bool closed = std::fclose(f) == 0;
  if (n != bytes.size() || !closed) {
    throw std::runtime_error(what_ + " " + path_ + ": write failed (" +
                             std::strerror(errno) + ")");
  }
  Commit();
}

void WriteFileAtomically(const std::string& path, const std::string& bytes,
                         const std::string& what) {
  OutputFile(path, what).WriteAndCommit(bytes);
}

}  // namespace finwing::assets
