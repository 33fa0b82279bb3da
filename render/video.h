// H.264 video in an MP4 file through Debian's libavcodec (libx264 encoder)
// and libavformat, written to a temporary file and renamed on Close().
#pragma once

#include <memory>
#include <string>

#include "render/image.h"

namespace finwing::render {

struct VideoSettings {
  int width = 640;   // [px], even
  int height = 480;  // [px], even
  double fps = 30;   // frames per second of the video, (0, 240]
  int crf = 20;      // x264 constant rate factor, [0, 51]: lower is better
};

class VideoWriter {
 public:
  // Opens `path` (through a temporary beside it). Throws RenderError for an
  // odd size, a frame rate out of range, a missing libx264 encoder or an
  // unwritable path.
  VideoWriter(const std::string& path, const VideoSettings& settings);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Encodes one frame of the settings' size.
  void Add(const Image& frame);
  // Flushes the encoder, writes the MP4 index and renames the file into
  // place. Without Close() nothing is left at the path.
  void Close();
  long frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  long frames_ = 0;
};

// What a video file holds, read back with libavformat/libavcodec (decoded
// frame count, not the container's claim).
struct VideoInfo {
  int width = 0;
  int height = 0;
  double fps = 0;
  long frames = 0;
  std::string codec;
};
VideoInfo ReadVideoInfo(const std::string& path);

}  // namespace finwing::render
