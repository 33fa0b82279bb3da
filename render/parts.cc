#include "render/parts.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "assets/output_file.h"
#include "render/error.h"

namespace finwing::render {
namespace {

namespace fs = std::filesystem;

constexpr char kManifest[] = "manifest.txt";
constexpr char kFramesJournal[] = ".finwing-frames";

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// "segment_000012.mp4": what VideoParts::Segment names.
bool IsSegment(const std::string& name) {
  if (name.size() != 18 || !StartsWith(name, "segment_")) return false;
  for (int i = 8; i < 14; ++i) {
    if (name[i] < '0' || name[i] > '9') return false;
  }
  return name.compare(14, 4, ".mp4") == 0;
}

// A temporary of assets::OutputFile (NAME.tmp-XXXXXX) of a file named
// `prefix`...: what a kill during a write leaves.
bool IsTemporary(const std::string& name, const std::string& prefix) {
  return StartsWith(name, prefix) && name.find(".tmp-") != std::string::npos;
}

void RemoveQuietly(const fs::path& path) {
  std::error_code ignored;
  fs::remove(path, ignored);
}

// Makes `dir` unless it is a folder already; `what` names the option.
void MakeFolder(const std::string& dir, const std::string& what) {
  struct stat st {};
  if (stat(dir.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) {
      throw RenderError(what + " " + dir + ": exists and is not a folder");
    }
    return;
  }
  if (mkdir(dir.c_str(), 0777) != 0) {
    throw RenderError(what + " " + dir + ": cannot write there (" +
                      std::strerror(errno) + ")");
  }
}

std::string Manifest(const std::string& fingerprint) {
  return "finwing render --video work folder\nfingerprint " + fingerprint +
         "\n";
}

}  // namespace

Digest& Digest::Bytes(const void* data, size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) {
    h_ ^= p[i];
    h_ *= 1099511628211ull;
  }
  return *this;
}

Digest& Digest::Int(int64_t x) { return Bytes(&x, sizeof(x)); }

Digest& Digest::Real(double x) { return Bytes(&x, sizeof(x)); }

Digest& Digest::Text(const std::string& s) {
  Int(static_cast<int64_t>(s.size()));
  return Bytes(s.data(), s.size());
}

Digest& Digest::Reals(const double* x, size_t n) {
  Int(static_cast<int64_t>(n));
  return Bytes(x, n * sizeof(double));
}

std::string Digest::Hex() const {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx",
                static_cast<unsigned long long>(h_));
  return buf;
}

VideoParts::VideoParts(const std::string& video) : dir_(video + ".parts") {
  struct stat st {};
  if (stat(video.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw RenderError("--video " + video +
                      ": is a directory, expected a file name");
  }
  MakeFolder(dir_, "--video");
}

VideoParts::~VideoParts() {
  if (removed_) return;
  std::error_code error;
  std::vector<fs::path> ours;
  for (const auto& e : fs::directory_iterator(dir_, error)) {
    const std::string name = e.path().filename().string();
    if (IsSegment(name)) return;
    if (name == kManifest || IsTemporary(name, "segment_") ||
        IsTemporary(name, kManifest)) {
      ours.push_back(e.path());
    }
  }
  // Nothing worth keeping: a run that failed early leaves no folder (and an
  // empty one only, should someone else's files be in it).
  for (const fs::path& p : ours) RemoveQuietly(p);
  RemoveQuietly(dir_);
}

int VideoParts::Begin(const std::string& fingerprint) {
  std::vector<fs::path> temporaries, segments;
  for (const auto& e : fs::directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    if (IsSegment(name)) {
      segments.push_back(e.path());
    } else if (IsTemporary(name, "segment_") || IsTemporary(name, kManifest)) {
      temporaries.push_back(e.path());
    } else if (name != kManifest) {
      throw RenderError("--video: " + dir_ + " holds " + name +
                        ", which finwing did not write; remove the folder " +
                        "or choose another --video");
    }
  }
  for (const fs::path& p : temporaries) fs::remove(p);
  const std::string manifest = dir_ + "/" + kManifest;
  const std::string expected = Manifest(fingerprint);
  int kept = 0;
  if (fs::exists(manifest) && Slurp(manifest) == expected) {
    while (fs::exists(Segment(kept))) ++kept;
  } else {
    // The manifest goes first: segments without one are never trusted.
    fs::remove(manifest);
  }
  // Segments past the first missing one (or all, without the manifest).
  for (const fs::path& p : segments) {
    if (std::stoi(p.filename().string().substr(8, 6)) >= kept) fs::remove(p);
  }
  if (kept == 0) assets::WriteFileAtomically(manifest, expected, "--video");
  return kept;
}

std::string VideoParts::Segment(int k) const {
  char name[32];
  std::snprintf(name, sizeof(name), "/segment_%06d.mp4", k);
  return dir_ + name;
}

std::vector<std::string> VideoParts::Segments(int count) const {
  std::vector<std::string> out;
  for (int k = 0; k < count; ++k) out.push_back(Segment(k));
  return out;
}

void VideoParts::Remove() {
  fs::remove_all(dir_);
  removed_ = true;
}

FramesFolder::FramesFolder(const std::string& dir) : dir_(dir) {
  MakeFolder(dir_, "--frames");
}

bool FramesFolder::Begin(const std::string& fingerprint) {
  for (const auto& e : fs::directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    if (IsTemporary(name, "frame_") || IsTemporary(name, kFramesJournal)) {
      fs::remove(e.path());
    }
  }
  const std::string journal = dir_ + "/" + kFramesJournal;
  const std::string expected =
      "finwing render --frames\nfingerprint " + fingerprint + "\n";
  resuming_ = fs::exists(journal) && Slurp(journal) == expected;
  if (!resuming_) assets::WriteFileAtomically(journal, expected, "--frames");
  return resuming_;
}

std::string FramesFolder::Frame(long k) const {
  char name[32];
  std::snprintf(name, sizeof(name), "/frame_%06ld.png", k);
  return dir_ + name;
}

bool FramesFolder::Kept(long k) const {
  return resuming_ && fs::exists(Frame(k));
}

void FramesFolder::Finish() { fs::remove(dir_ + "/" + kFramesJournal); }

}  // namespace finwing::render
