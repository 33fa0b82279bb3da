// H.264 video in an MP4 file through Debian's libavcodec (libx264 encoder)
// and libavformat, written to a temporary file and renamed on Close(). The
// bytes depend only on the frames and the settings: one encoder thread
// (x264's output changes with its thread count), no wall-clock or library
// version tags, and headers that do not depend on the content, so that
// separately encoded segments join into one stream (JoinVideos).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/image.h"

namespace finwing::render {

struct VideoSettings {
  int width = 640;   // [px], even
  int height = 480;  // [px], even
  double fps = 30;   // frames per second of the video, (0, 240]
  int crf = 20;      // x264 constant rate factor, [0, 51]: lower is better
  // Frames from one keyframe to the next; 0: two seconds of video.
  int keyframe_interval = 0;
};

// Throws RenderError, naming `path`, for settings VideoWriter would refuse:
// an odd size, a frame rate out of range, a missing libx264 encoder.
void CheckVideoSettings(const std::string& path, const VideoSettings& settings);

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
  // Flushes the encoder, writes the MP4 index, syncs the file to disk and
  // renames it into place. Without Close() nothing is left at the path.
  void Close();
  long frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  long frames_ = 0;
};

// Joins MP4 files written by VideoWriter with the same settings into one at
// `path` (written whole or not at all) without re-encoding: each part's
// packets are copied with their timestamps moved on by the frames before
// it. Throws RenderError, e.g. for parts whose stream headers differ.
void JoinVideos(const std::vector<std::string>& parts, const std::string& path,
                double fps);

// What a video file holds, read back with libavformat/libavcodec (decoded
// frame count, not the container's claim).
struct VideoInfo {
  int width = 0;
  int height = 0;
  double fps = 0;
  long frames = 0;
  std::string codec;
  double duration = 0;  // the container's [s]
  // Presentation times of the first and last decoded frames [s].
  double first_time = 0, last_time = 0;
};
VideoInfo ReadVideoInfo(const std::string& path);

}  // namespace finwing::render
