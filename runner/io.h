// Output files that are never left half-written: content goes to a
// temporary file next to the target and is renamed over it on Commit().
#pragma once

#include <fstream>
#include <string>

namespace finwing::cli {

class AtomicFile {
 public:
  // Throws std::runtime_error naming the path when it cannot be written.
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  void Commit();

 private:
  std::string path_;
  std::string tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

void WriteFileAtomic(const std::string& path, const std::string& content);
// Creates `dir` (and parents); throws with a clear message if impossible or
// not writable.
void EnsureOutputDir(const std::string& dir);
std::string ReadFile(const std::string& path);

}  // namespace finwing::cli
