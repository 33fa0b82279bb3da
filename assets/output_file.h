// An output file that appears whole or not at all: everything is written to
// a temporary file beside the target, renamed onto it by Commit(). An
// OutputFile destroyed without Commit() (an error, an exception) removes its
// temporary, so a failed command leaves no partial file behind.
#pragma once

#include <string>

namespace finwing::assets {

class OutputFile {
 public:
  // Creates the temporary file now, so that an unwritable path fails before
  // any work is done. `what` names the option or role in messages (e.g.
  // "--out"). Throws std::runtime_error naming the path and the reason.
  OutputFile(std::string path, const std::string& what);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& path() const { return path_; }
  // Where to write until Commit().
  const std::string& temp_path() const { return temp_path_; }
  // Renames the temporary onto path(). Throws std::runtime_error.
  void Commit();
  // Writes `bytes` as the whole file and commits it.
  void WriteAndCommit(const std::string& bytes);

 private:
  std::string path_;
  std::string what_;
  std::string temp_path_;
  bool committed_ = false;
};

// Writes `bytes` to `path` through an OutputFile.
void WriteFileAtomically(const std::string& path, const std::string& bytes,
                         const std::string& what);

}  // namespace finwing::assets
