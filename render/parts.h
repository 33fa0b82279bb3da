// What lets RenderVideo resume: a digest of everything the frames depend on,
// the MP4's work folder of complete segments and the PNG folder's journal.
// A file is trusted only under its final name, which it gets by a rename
// once whole, and only next to a manifest of the same fingerprint, so that
// a kill at any moment leaves nothing half-written that a later run keeps.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace finwing::render {

// 64-bit FNV-1a over typed values: a fingerprint, not a checksum against
// tampering.
class Digest {
 public:
  Digest& Bytes(const void* data, size_t size);
  Digest& Int(int64_t x);
  Digest& Real(double x);  // its bits: -0.0 and 0.0 differ
  // Length first, so that ("ab", "c") and ("a", "bc") differ.
  Digest& Text(const std::string& s);
  Digest& Reals(const double* x, size_t n);
  std::string Hex() const;

 private:
  uint64_t h_ = 14695981039346656037ull;
};

// VIDEO.parts/: manifest.txt and segment_000000.mp4, segment_000001.mp4, ...
class VideoParts {
 public:
  // Makes the folder beside `video` if it is missing; throws RenderError
  // ("cannot write") where it cannot, before any work is done.
  explicit VideoParts(const std::string& video);
  // Unless Remove() ran: removes the folder when it holds no complete
  // segment, and leaves it to a later run otherwise.
  ~VideoParts();
  VideoParts(const VideoParts&) = delete;
  VideoParts& operator=(const VideoParts&) = delete;

  // The number k of complete segments 0 .. k-1 an earlier run with the same
  // `fingerprint` left, which are kept; any other content is removed and a
  // fresh manifest written (k = 0). Throws RenderError when the folder holds
  // files finwing did not write.
  int Begin(const std::string& fingerprint);
  std::string Segment(int k) const;
  std::vector<std::string> Segments(int count) const;
  // Removes the folder and everything in it.
  void Remove();
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  bool removed_ = false;
};

// DIR/.finwing-frames holds the fingerprint of the frames being written into
// DIR until all of them are.
class FramesFolder {
 public:
  // Makes DIR if it is missing. Throws RenderError.
  explicit FramesFolder(const std::string& dir);
  // True when an earlier run with the same `fingerprint` stopped part-way:
  // its frames are kept. Otherwise records the fingerprint (frames already
  // there are written again). Removes temporaries of interrupted writes.
  bool Begin(const std::string& fingerprint);
  std::string Frame(long k) const;
  // Whether frame k is kept from the earlier run.
  bool Kept(long k) const;
  // All frames are written: removes the journal.
  void Finish();

 private:
  std::string dir_;
  bool resuming_ = false;
};

}  // namespace finwing::render
