// `finwing render` as one call: from the command's options, a still image,
// a montage or a strobe image of one period, a video and/or PNG frames, or
// the bench figures; the text the command prints.
#pragma once

#include <cmath>
#include <functional>
#include <string>

#include "plugins/host/simulation.h"
#include "render/overlay.h"

namespace finwing::render {

// Puts a freshly loaded model into the initial state of a run of
// `simulated` seconds (> 0) and returns the period of its motion [s], 0 if
// it has none. finwing render passes the start of `finwing run`.
using StartModel = std::function<double(Simulation& sim, double simulated)>;

struct RenderRequest {
  std::string model;       // MJCF file
  StartModel start_model;  // required
  // What to make: a still image (`out` alone), a montage, a strobe image,
  // or a video and/or frames; `bench` instead times a montage and a video.
  std::string out;     // PNG file of a still, montage or strobe image
  int montage = -1;    // panels over one period, >= 1; < 0: no montage
  int strobe = -1;     // instants in one image, >= 1; < 0: no strobe image
  std::string video;   // MP4 file (H.264), ".mp4"
  std::string frames;  // folder of PNG frames
  bool bench = false;
  // Times [s], simulated.
  double period = 0;    // of the motion; 0: start_model's
  double start = 0;     // before the first instant
  double duration = 0;  // of a video, > 0
  double fps = 30;      // video frames per second
  double slowdown = 1;  // video seconds per simulated second
  // The look.
  std::string size = "640x480";  // WIDTHxHEIGHT of an image or panel [px]
  int samples = -1;              // multisampling; < 0: the model's
  int columns = 0;               // montage columns; 0: rows of at most four
  std::string camera = "top";    // as ParseCameraSpec reads it
  // Overrides of the camera's distance [m] and angles [deg]; 0 and NaN:
  // the camera's own.
  double distance = 0, azimuth = NAN, elevation = NAN;
  std::string strobe_frame;  // "world" or "body"; empty: DefaultStrobeFrame
  bool shadows = false;
  OverlayOptions overlays;
  // Video only: VideoJob's segment_frames, stop_after_frames, fingerprint
  // and on_frame.
  int segment_frames = 0;
  long stop_after_frames = -1;
  std::string fingerprint;
  std::function<void(long done, long total)> on_frame;
};

// Makes what `request` asks for and returns the lines finwing render
// prints: "FILE: WIDTHxHEIGHT", the video's frames and speed, or the bench
// figures. SIGINT and SIGTERM during a video stop it after the frame in hand
// (RenderInterrupted); what is complete stays for the same request to
// resume. Throws RenderError naming the options of a bad request.
std::string Render(const RenderRequest& request);

}  // namespace finwing::render
