#include "render/renderer.h"

#include <algorithm>
#include <cstdio>

#include "render/error.h"

namespace finwing::render {
namespace {

// MuJoCo's font scale (100..300 in steps of 50) for an image height, so that
// text stays legible on large images.
int FontScale(int height) {
  if (height >= 1400) return 200;
  if (height >= 800) return 150;
  return 100;
}

}  // namespace

RenderSize ParseSize(const std::string& text, const std::string& what) {
  int w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &extra) != 2 || w < 1 ||
      h < 1) {
    throw RenderError(what + " " + text +
                      ": expected WIDTHxHEIGHT in pixels, e.g. 640x480");
  }
  return {w, h};
}

Renderer::Renderer(const mjModel* m, RenderSize size, int samples,
                   int max_geoms, bool shadows)
    : m_(m), size_(size) {
  const int offw = m->vis.global.offwidth, offh = m->vis.global.offheight;
  if (size.width < 1 || size.height < 1 || size.width > offw ||
      size.height > offh) {
    throw RenderError(
        "image size " + std::to_string(size.width) + "x" +
        std::to_string(size.height) + " does not fit the model's off-screen " +
        "buffer of " + std::to_string(offw) + "x" + std::to_string(offh) +
        " (1 <= width <= offwidth, 1 <= height <= offheight); raise " +
        "<visual><global offwidth=\"...\" offheight=\"...\"/> in the model " +
        "or ask for a smaller --size");
  }
  gl_ = std::make_unique<GlContext>();
  mjv_defaultScene(&scn_);
  mjv_defaultOption(&opt_);
  mjr_defaultContext(&con_);
  mjv_defaultFreeCamera(m, &cam_);
  mjv_makeScene(m, &scn_, max_geoms);
  scn_.flags[mjRND_SHADOW] = shadows;
  // mjr_makeContext sizes the off-screen buffer and its samples from the
  // model. The buffer need only be as large as the image (MuJoCo clears and
  // multisamples all of it every frame), and the samples may be overridden:
  // set both for the call only, then restore the model's own values.
  mjModel* mutable_m = const_cast<mjModel*>(m);
  const mjVisual vis = m->vis;
  mutable_m->vis.global.offwidth = size.width;
  mutable_m->vis.global.offheight = size.height;
  if (samples >= 0) mutable_m->vis.quality.offsamples = samples;
  mjr_makeContext(m, &con_, FontScale(size.height));
  mutable_m->vis = vis;
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) {
    throw RenderError("OSMesa: MuJoCo's off-screen buffer is not available");
  }
  pixels_.reset(
      new unsigned char[3 * static_cast<size_t>(size.width) * size.height]);
}

Renderer::~Renderer() {
  mjr_freeContext(&con_);
  mjv_freeScene(&scn_);
}

void Renderer::BeginScene(mjData* d, mjvCamera cam, double zoom) {
  cam_ = cam;
  mjv_updateScene(m_, d, &opt_, nullptr, &cam_, mjCAT_ALL, &scn_);
  if (zoom == 1) return;
  // MuJoCo sets the frustum at the near plane from the model's fovy. A
  // distant camera also wants a distant near plane, or the depth buffer
  // loses its resolution: move it to half the distance and narrow the
  // frustum by `zoom`.
  for (mjvGLCamera& c : scn_.camera) {
    const float near =
        std::max(c.frustum_near, 0.5f * static_cast<float>(cam.distance));
    const float k = near / c.frustum_near / static_cast<float>(zoom);
    c.frustum_near = near;
    c.frustum_top *= k;
    c.frustum_bottom *= k;
    c.frustum_center *= k;
  }
}

int Renderer::AddGeomsOf(mjData* d) {
  const int first = scn_.ngeom;
  mjv_addGeoms(m_, d, &opt_, nullptr, mjCAT_DYNAMIC, &scn_);
  return first;
}

mjvGeom* Renderer::AddDecor() {
  if (scn_.ngeom >= scn_.maxgeom) return nullptr;
  mjvGeom* g = scn_.geoms + scn_.ngeom++;
  mjv_initGeom(g, mjGEOM_NONE, nullptr, nullptr, nullptr, nullptr);
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->category = mjCAT_DECOR;
  g->segid = -1;
  return g;
}

void Renderer::Draw() {
  mjr_render({0, 0, size_.width, size_.height}, &scn_, &con_);
}

void Renderer::Overlay(int gridpos, const std::string& left,
                       const std::string& right, bool big) {
  mjr_overlay(big ? mjFONT_BIG : mjFONT_NORMAL, gridpos,
              {0, 0, size_.width, size_.height}, left.c_str(),
              right.empty() ? nullptr : right.c_str(), &con_);
}

Image Renderer::Read() {
  mjr_readPixels(pixels_.get(), nullptr, {0, 0, size_.width, size_.height},
                 &con_);
  return FromBottomUpRows(pixels_.get(), size_.width, size_.height);
}

mjvGLCamera Renderer::gl_camera() const {
  return mjv_averageCamera(scn_.camera, scn_.camera + 1);
}

}  // namespace finwing::render
