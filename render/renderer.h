// Off-screen rendering of one model: OSMesa context, MuJoCo's abstract scene
// (mjvScene) and GPU context (mjrContext) in its off-screen buffer, and
// read-back into an Image. One thread at a time.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "render/gl_context.h"
#include "render/image.h"

namespace finwing::render {

struct RenderSize {
  int width = 640;
  int height = 480;
};

// "640x480" -> {640, 480}; `what` names the option in messages.
RenderSize ParseSize(const std::string& text, const std::string& what);

class Renderer {
 public:
  // Images of `size` pixels, which must fit the model's off-screen buffer
  // (<visual><global offwidth offheight>). `samples` overrides the model's
  // multisampling (<visual><quality offsamples>) when >= 0. `max_geoms`
  // bounds the scene (model geoms, overlays and strobe copies). `shadows`
  // draws the shadows of the model's shadow-casting lights, which costs a
  // second pass of the scene per light.
  // Throws RenderError.
  Renderer(const mjModel* m, RenderSize size, int samples = -1,
           int max_geoms = 4000, bool shadows = true);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width() const { return size_.width; }
  int height() const { return size_.height; }
  const mjModel* model() const { return m_; }
  // MuJoCo's multisample count actually used (clamped by the driver).
  int samples() const { return con_.offSamples; }
  mjvOption& option() { return opt_; }
  mjvScene& scene() { return scn_; }

  // Starts a frame: the scene of state `d` seen from `cam` (all categories),
  // with the field of view narrowed `zoom` times (Camera::zoom()).
  void BeginScene(mjData* d, mjvCamera cam, double zoom = 1);
  // Appends the moving geoms of another state `d` (strobe instants); returns
  // the index of the first geom added.
  int AddGeomsOf(mjData* d);
  // A free decor geom slot, initialised; nullptr when the scene is full.
  mjvGeom* AddDecor();
  // Draws the scene into the off-screen buffer.
  void Draw();
  // Text in a corner of the image (mjtGridPos) over a shaded box; `right`
  // is the second column (may be empty).
  void Overlay(int gridpos, const std::string& left, const std::string& right,
               bool big = false);
  // Reads the drawn image back.
  Image Read();
  // The camera of the last Draw(), as MuJoCo used it (mono average).
  mjvGLCamera gl_camera() const;

 private:
  const mjModel* m_;
  RenderSize size_;
  std::unique_ptr<GlContext> gl_;
  mjvScene scn_{};
  mjvOption opt_{};
  mjrContext con_{};
  mjvCamera cam_{};
  std::unique_ptr<unsigned char[]> pixels_;
};

}  // namespace finwing::render
