// Files that appear whole or not at all, and output folders that a failed
// command leaves as it found them. Every finwing output (meshes, images,
// videos, tables, JSON) is written through these.
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace finwing::assets {

// An output file written to a temporary beside the target and renamed onto
// it by Commit(). One destroyed without Commit() (an error, an exception)
// removes its temporary, so no partial file is left behind.
class OutputFile {
 public:
  // Creates the temporary now, so that an unwritable path fails before any
  // work is done. `what` names the option or role in messages (e.g.
  // "--out"); empty, the message starts with the path. Throws
  // std::runtime_error naming the path and the reason.
  explicit OutputFile(std::string path, std::string what = {});
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& path() const { return path_; }
  // Where to write until Commit(), for writers that open files themselves.
  const std::string& temp_path() const { return temp_path_; }
  // A stream onto the temporary (opened on first use).
  std::ofstream& stream();
  // Flushes the stream, if used; throws std::runtime_error naming the file
  // when the bytes did not all reach it (a full disk).
  void Flush();
  // Flushes the stream, if used, and renames the temporary onto path().
  // Throws std::runtime_error.
  void Commit();
  // Writes `bytes` as the whole file and commits it.
  void WriteAndCommit(const std::string& bytes);

 private:
  std::string Where() const;  // "what path" or "path"
  std::string path_;
  std::string what_;
  std::string temp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes `bytes` to `path` through an OutputFile.
void WriteFileAtomically(const std::string& path, const std::string& bytes,
                         const std::string& what = {});

// Creates `dir` (and parents); throws std::runtime_error with a clear
// message if impossible or not writable.
void EnsureOutputDir(const std::string& dir);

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

// The whole file; throws std::runtime_error naming the path.
std::string ReadFile(const std::string& path);

}  // namespace finwing::assets
