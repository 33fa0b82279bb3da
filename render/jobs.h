// What `finwing render` makes, as library calls: one image, a montage of N
// instants over one period, a strobe image of N instants, and a video or PNG
// frames. Each runs the simulation first (recording the instants), then
// renders them with one arrow scale and one camera fit.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "plugins/host/simulation.h"
#include "render/camera.h"
#include "render/compose.h"
#include "render/draw.h"
#include "render/image.h"
#include "render/overlay.h"
#include "render/renderer.h"

namespace finwing::render {

struct CommonJob {
  RenderSize size;   // one image or panel [px]
  int samples = -1;  // multisampling; < 0: the model's offsamples
  // The lights' shadows. Off by default: they double llvmpipe's render time
  // and the top views of floorless swimmers show next to none of them.
  bool shadows = false;
  CameraSpec camera;  // default: top view fitted to the instants
  OverlayOptions overlays;
  double start = 0;  // [s] simulated before the first instant
};

// `count` instants equally spaced over one period from `start`:
// start + k period / count, k = 0 .. count-1.
std::vector<double> PeriodTimes(double start, double period, int count);

// One image of the state at `start`.
Image RenderStill(Simulation& sim, const CommonJob& job);

struct MontageJob {
  CommonJob common;
  int count = 8;      // panels, >= 1
  double period = 0;  // [s], > 0
  int columns = 0;    // 0: rows of at most four
  int gap = 4;        // [px] between panels
};
// Panels in MontageLayout order, each captioned with its phase k/N.
Image RenderMontage(Simulation& sim, const MontageJob& job);

struct StrobeJob {
  CommonJob common;
  int count = 8;                     // instants, >= 1
  double period = 0;                 // [s], > 0
  std::optional<StrobeFrame> frame;  // default DefaultStrobeFrame(model)
};
Image RenderStrobe(Simulation& sim, const StrobeJob& job);

struct VideoJob {
  CommonJob common;
  double duration = 0;  // simulated [s], > 0
  double fps = 30;      // video frame rate
  double slowdown = 1;  // video seconds per simulated second, > 0
  std::string video;    // MP4 path, or empty
  std::string frames;   // PNG frames folder, or empty
  int crf = 20;
  // Frames per MP4 segment, >= 1; 0: two seconds of video.
  int segment_frames = 0;
  // Joins the fingerprint that lets a later run resume (e.g. the program's
  // version and the command's own options).
  std::string fingerprint;
  // Called with the frames rendered so far by this run and the number it
  // renders (those an interrupted earlier run left are not rendered again).
  std::function<void(long done, long total)> on_frame;
  // Polled after every frame; true stops the run with RenderInterrupted,
  // keeping what is complete for a later run (Ctrl-C).
  std::function<bool()> stop_requested;
  // For tests: stop as if interrupted after this many frames; < 0: never.
  long stop_after_frames = -1;
};
struct VideoStats {
  long frames = 0;
  long resumed_frames = 0;      // kept from an interrupted earlier run
  double simulate_seconds = 0;  // wall time of the simulation
  double render_seconds = 0;    // wall time of rendering and encoding
};
// Frames at simulated times start + k / (fps slowdown), k < round(duration
// fps slowdown), into the MP4 and/or the folder (frame_000000.png, ...).
//
// Resumable: the MP4 is encoded in segments of `segment_frames`, each an
// MP4 of its own in the folder `video` + ".parts" under its final name only
// once complete, next to a manifest with the fingerprint of everything the
// frames depend on; at the end they are joined into `video` and the folder
// goes. A later run with the same fingerprint keeps the complete segments
// (and the PNG frames already written) and renders the rest; one with
// another starts afresh. Either way the bytes are those of an uninterrupted
// run. Throws RenderInterrupted when stopped, RenderError otherwise.
VideoStats RenderVideo(Simulation& sim, const VideoJob& job);

}  // namespace finwing::render
