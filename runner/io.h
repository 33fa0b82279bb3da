// Output files that are never left half-written: content goes to a
// temporary file next to the target and is renamed over it on Commit().
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace finwing::cli {

class AtomicFile {
 public:
  // Throws std::runtime_error naming the path when it cannot be written.
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  // The temporary file the content goes to before Commit().
  const std::string& temp_path() const { return tmp_; }
  void Commit();

 private:
  std::string path_;
  std::string tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// The output folder of a command that writes its results at the end: the
// constructor creates it (and its parents) as EnsureOutputDir does; unless
// Keep() was called, the destructor removes the folders it created while
// they are still empty, so a command that fails leaves nothing behind.
class OutputFolder {
 public:
  explicit OutputFolder(const std::string& dir);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  void Keep() { keep_ = true; }

 private:
  std::vector<std::string> created_;  // outermost first
  bool keep_ = false;
};

void WriteFileAtomic(const std::string& path, const std::string& content);
// Creates `dir` (and parents); throws with a clear message if impossible or
// not writable.
void EnsureOutputDir(const std::string& dir);
std::string ReadFile(const std::string& path);

}  // namespace finwing::cli
